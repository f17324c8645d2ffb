% putinterval of a string into an array is a typecheck
[1 2 3] 0 "ab" putinterval
% expect error: typecheck in 'putinterval'
