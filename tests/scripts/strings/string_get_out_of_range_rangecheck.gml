% get past the end of a string
"abc" 3 get
% expect error: rangecheck in 'get'
