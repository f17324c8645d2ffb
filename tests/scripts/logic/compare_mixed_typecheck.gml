% a number and a string cannot be ordered
1 "a" lt
% expect error: typecheck in 'lt'
