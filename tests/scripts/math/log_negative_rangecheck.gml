% the logarithm of a negative number is a rangecheck
-10 log
% expect error: rangecheck in 'log'
