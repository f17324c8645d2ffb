% [ and << also continue the entry onto the next line
% mode: repl
% stdin: [ 1
% stdin: 2 ]
% stdin: clear << /a
% stdin: 5 >> .a
% expect: stack: [1 2]
% expect: stack: 5
