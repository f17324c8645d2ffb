% = writes the text form of simple values
42 = -1.5 = true = "text" = /name = /exe cvx =
% expect: 42
% expect: -1.5
% expect: true
% expect: text
% expect: name
% expect: exe
