% a path with nothing on the stack
.a
% expect error: stackunderflow
