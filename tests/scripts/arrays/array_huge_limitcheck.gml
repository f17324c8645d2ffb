% an array beyond the implementation limit is a limitcheck
1000000000000 array
% expect error: limitcheck in 'array'
