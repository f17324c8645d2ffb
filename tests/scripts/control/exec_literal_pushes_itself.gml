% exec of a literal value (number, string, literal name) leaves it on the stack
7 exec = "s" exec = /lit exec == [1 2] exec ==
% expect: 7
% expect: s
% expect: /lit
% expect: [1 2]
