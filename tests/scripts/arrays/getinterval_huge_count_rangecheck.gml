% a count so large that index+count overflows 64 bits must be a rangecheck, not a crash
[1 2 3] 1 9223372036854775807 getinterval
% expect error: rangecheck in 'getinterval'
