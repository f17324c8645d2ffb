% default's first operand must be a name
5 6 default
% expect error: typecheck in 'default'
