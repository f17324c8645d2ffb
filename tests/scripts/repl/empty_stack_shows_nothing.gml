% with an empty stack nothing is shown
% mode: repl
% stdin: 1 pop
% stdin: 7 =
% stdin: 8
% expect: 7
% expect: stack: 8
