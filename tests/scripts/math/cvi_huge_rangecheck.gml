% a real beyond the integer range cannot be converted
1e20 cvi
% expect error: rangecheck in 'cvi'
