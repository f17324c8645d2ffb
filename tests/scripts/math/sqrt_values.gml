% sqrt always gives a real
16 sqrt = 2 sqrt = 0 sqrt = 2.25 sqrt =
% expect: 4.0
% expect: 1.41421356237
% expect: 0.0
% expect: 1.5
