% the logarithm of 0 is a rangecheck
0 ln
% expect error: rangecheck in 'ln'
