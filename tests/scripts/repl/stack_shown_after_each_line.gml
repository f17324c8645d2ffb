% the REPL shows the stack after each line, bottom first
% mode: repl
% stdin: 1 2 3
% stdin: add
% stdin: "s" (1,2)
% expect: stack: 1 2 3
% expect: stack: 1 5
% expect: stack: 1 5 "s" (1,2)
