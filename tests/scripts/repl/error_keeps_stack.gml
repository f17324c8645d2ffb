% an error prints its report and keeps the stack as it was before the failing operator
% mode: repl
% stdin: 1 2
% stdin: 1 "a" add
% stdin: pop pop add
% expect: stack: 1 2
% expect: stack: 1 2 1 "a"
% expect: stack: 3
% expect error: typecheck in 'add'
% expect stderr: <stdin>:1:7: typecheck in 'add'
