% pstack of an empty stack prints nothing
pstack "end" =
% expect: end
