% a string beyond the size limit
1000000000000 string
% expect error: limitcheck in 'string'
