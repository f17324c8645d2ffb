% the destination must be at least as long as the source
[1 2 3] [0 0] copy
% expect error: rangecheck in 'copy'
