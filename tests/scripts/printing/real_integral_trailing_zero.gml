% integral reals print with a trailing .0, integers without
2.0 = 2 = 1e10 = -3.0 = 0.0 = 100 10 div =
% expect: 2.0
% expect: 2
% expect: 10000000000.0
% expect: -3.0
% expect: 0.0
% expect: 10.0
