% sub: a b sub is a - b
3 10 sub = 10 3 sub = 2.5 0.5 sub =
% expect: -7
% expect: 7
% expect: 2.0
