% a path needs a dictionary on the stack
5 .a
% expect error: typecheck
