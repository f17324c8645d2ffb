% bind takes a procedure
5 bind
% expect error: typecheck in 'bind'
