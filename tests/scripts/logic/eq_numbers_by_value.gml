% eq compares numbers by value across integer and real
1 1.0 eq = 2 3 eq = -0.0 0 eq = 3 3 eq =
% expect: true
% expect: false
% expect: true
% expect: true
