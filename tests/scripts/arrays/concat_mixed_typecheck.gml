% concat needs two strings or two arrays
[1] "a" concat
% expect error: typecheck in 'concat'
