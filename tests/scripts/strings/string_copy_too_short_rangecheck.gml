% the destination must be long enough
"abc" 2 string copy
% expect error: rangecheck in 'copy'
