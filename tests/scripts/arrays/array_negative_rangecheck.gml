% a negative size is a rangecheck
-1 array
% expect error: rangecheck in 'array'
