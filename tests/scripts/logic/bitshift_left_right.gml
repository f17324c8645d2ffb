% positive shifts go left, negative shifts right
1 3 bitshift = 16 -2 bitshift = 255 -8 bitshift = 1 62 bitshift = 1 0 bitshift =
% expect: 8
% expect: 4
% expect: 0
% expect: 4611686018427387904
% expect: 1
