% 0 j roll does nothing
1 2 0 5 roll pstack
% expect: 2
% expect: 1
