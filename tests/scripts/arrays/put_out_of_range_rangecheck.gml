% put past the end is a rangecheck
[1 2] 2 0 put
% expect error: rangecheck in 'put'
