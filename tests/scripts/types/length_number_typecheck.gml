% length of a number is a typecheck
42 length
% expect error: typecheck in 'length'
