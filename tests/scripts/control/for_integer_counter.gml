% for pushes the counter before each run; integers stay integers
0 1 3 {} for pstack clear
1 2 10 {=} for
% expect: 3
% expect: 2
% expect: 1
% expect: 0
% expect: 1
% expect: 3
% expect: 5
% expect: 7
% expect: 9
