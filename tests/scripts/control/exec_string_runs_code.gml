% an executable string is read and run as code
"3 4 mul" cvx exec = "" cvx exec count =
% expect: 12
% expect: 0
