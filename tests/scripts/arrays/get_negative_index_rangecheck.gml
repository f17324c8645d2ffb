% a negative index is a rangecheck
[1 2] -1 get
% expect error: rangecheck in 'get'
