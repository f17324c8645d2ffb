% input that ends inside an open { is reported as a syntax error
% mode: repl
% stdin: 1 2
% stdin: { 3
% expect: stack: 1 2
% expect: stack: 1 2
% expect error: syntaxerror
% expect stderr: unterminated procedure
