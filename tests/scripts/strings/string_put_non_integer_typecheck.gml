% a string element must be an integer
"abc" 0 "x" put
% expect error: typecheck in 'put'
