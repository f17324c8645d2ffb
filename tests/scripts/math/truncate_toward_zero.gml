% truncate drops the fraction
3.7 truncate = -3.7 truncate = 5 truncate = 0.2 truncate =
% expect: 3.0
% expect: -3.0
% expect: 5
% expect: 0.0
