% cvn takes a string
5 cvn
% expect error: typecheck in 'cvn'
