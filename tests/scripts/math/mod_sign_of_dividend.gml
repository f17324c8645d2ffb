% mod's result has the sign of the dividend
7 3 mod = -7 3 mod = 7 -3 mod = -7 -3 mod = 6 3 mod =
% expect: 1
% expect: -1
% expect: 1
% expect: -1
% expect: 0
