% a syntax error in a line keeps the stack of earlier lines
% mode: repl
% stdin: 4 5
% stdin: (text)
% stdin: add
% expect: stack: 4 5
% expect: stack: 4 5
% expect: stack: 9
% expect error: syntaxerror
% expect stderr: double quotes
