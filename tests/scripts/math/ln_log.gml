% natural and base-10 logarithms
1 ln = 100 log = 1000 log = 1 log = 10 ln 2.302585093 sub abs 1e-9 lt =
% expect: 0.0
% expect: 2.0
% expect: 3.0
% expect: 0.0
% expect: true
