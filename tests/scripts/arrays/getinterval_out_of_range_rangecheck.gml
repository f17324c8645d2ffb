% an interval past the end is a rangecheck
[1 2 3] 2 2 getinterval
% expect error: rangecheck in 'getinterval'
