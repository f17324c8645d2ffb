% after an error the session goes on with the next line
% mode: repl
% stdin: nosuch
% stdin: "still here" =
% expect: still here
% expect error: undefined
