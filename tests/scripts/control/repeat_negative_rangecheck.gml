% a negative repeat count is a rangecheck
-1 {} repeat
% expect error: rangecheck in 'repeat'
