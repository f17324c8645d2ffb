% n copy duplicates the top n values in order
1 2 3 2 copy pstack
% expect: 3
% expect: 2
% expect: 3
% expect: 2
% expect: 1
