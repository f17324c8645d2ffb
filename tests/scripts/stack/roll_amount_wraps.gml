% j is taken modulo n: 3 7 roll is 3 1 roll
1 2 3 3 7 roll pstack
% expect: 2
% expect: 1
% expect: 3
