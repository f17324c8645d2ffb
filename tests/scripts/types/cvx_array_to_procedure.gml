% cvx makes an array executable, so exec runs it
[1 2 /add cvx] cvx dup == exec =
% expect: {1 2 add}
% expect: 3
