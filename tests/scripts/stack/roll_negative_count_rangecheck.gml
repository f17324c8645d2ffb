% a negative count is a rangecheck
1 2 3 -1 1 roll
% expect error: rangecheck in 'roll'
