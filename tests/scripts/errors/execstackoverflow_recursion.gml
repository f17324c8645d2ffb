% deep recursion that is not a tail call exhausts the execution stack
/f {f 1 pop} def f
% expect error: execstackoverflow
% expect stderr: in 'f' at
