% an index near 2^63 must be a rangecheck, not a crash
"abc" 9223372036854775807 1 getinterval
% expect error: rangecheck in 'getinterval'
