% integer multiplication
6 7 mul = -3 4 mul = 0 -5 mul =
% expect: 42
% expect: -12
% expect: 0
