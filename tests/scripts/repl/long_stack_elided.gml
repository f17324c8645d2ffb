% a long stack shows only its top 24 values
% mode: repl
% stdin: 1 1 26 {} for
% expect: stack: ... (2 more) 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26
