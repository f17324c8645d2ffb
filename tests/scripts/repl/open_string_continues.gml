% a string left open continues onto the next line
% mode: repl
% stdin: "abc
% stdin: def" length
% expect: stack: 7
