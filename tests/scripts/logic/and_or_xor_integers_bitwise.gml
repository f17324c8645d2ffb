% on integers, and or xor are bitwise
12 10 and = 12 10 or = 12 10 xor = -1 255 and = 0 0 or =
% expect: 8
% expect: 14
% expect: 6
% expect: 255
% expect: 0
