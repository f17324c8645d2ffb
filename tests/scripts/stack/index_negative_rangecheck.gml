% a negative index is a rangecheck
1 2 -1 index
% expect error: rangecheck in 'index'
