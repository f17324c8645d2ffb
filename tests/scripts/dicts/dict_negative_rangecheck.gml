% a negative dictionary size is a rangecheck
-1 dict
% expect error: rangecheck in 'dict'
