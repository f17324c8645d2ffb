% the body of if must be a procedure
true 5 if
% expect error: typecheck in 'if'
