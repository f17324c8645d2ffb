% a line with an unbalanced { continues onto the next line
% mode: repl
% stdin: /f { 1
% stdin: 2 add } def
% stdin: f
% expect: stack: 3
