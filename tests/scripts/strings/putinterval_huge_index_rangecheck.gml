% putinterval at an index near 2^63 must be a rangecheck, not a crash
"abc" 9223372036854775807 "x" putinterval
% expect error: rangecheck in 'putinterval'
