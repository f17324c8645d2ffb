% the source must fit from the index
[1 2 3] 2 [7 8] putinterval
% expect error: rangecheck in 'putinterval'
