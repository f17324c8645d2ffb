% n j roll with j > 0 moves the top j values down: 3 4 5 becomes 5 3 4
1 2 3 4 5 3 1 roll pstack
% expect: 4
% expect: 3
% expect: 5
% expect: 2
% expect: 1
