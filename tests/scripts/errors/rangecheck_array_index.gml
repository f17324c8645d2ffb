% an array index past the end
[1 2 3] 10 get
% expect error: rangecheck in 'get'
