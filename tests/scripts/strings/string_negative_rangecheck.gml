% a negative length is a rangecheck
-3 string
% expect error: rangecheck in 'string'
