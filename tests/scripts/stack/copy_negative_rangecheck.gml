% a negative copy count is a rangecheck
1 2 -1 copy
% expect error: rangecheck in 'copy'
