% the square root of a negative number is a rangecheck
-1 sqrt
% expect error: rangecheck in 'sqrt'
