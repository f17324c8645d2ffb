% n string gives n zero bytes
3 string dup length = 0 get = 2 string ==
% expect: 3
% expect: 0
% expect: "\0\0"
