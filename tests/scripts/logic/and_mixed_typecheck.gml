% and needs two booleans or two integers
true 1 and
% expect error: typecheck in 'and'
