% real products print with up to 12 significant digits
1.5 2 mul = 0.1 3 mul = -2.5 -2.5 mul =
% expect: 3.0
% expect: 0.3
% expect: 6.25
