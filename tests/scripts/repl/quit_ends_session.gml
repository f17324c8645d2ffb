% quit ends the session; later lines are not read
% mode: repl
% stdin: 1
% stdin: quit
% stdin: 2 =
% expect: stack: 1
