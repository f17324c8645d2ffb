% idiv truncates toward zero
7 2 idiv = -7 2 idiv = 7 -2 idiv = -7 -2 idiv = 3 4 idiv =
% expect: 3
% expect: -3
% expect: -3
% expect: 3
% expect: 0
