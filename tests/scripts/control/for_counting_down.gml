% a negative increment counts down to the limit
10 -3 1 {=} for
% expect: 10
% expect: 7
% expect: 4
% expect: 1
