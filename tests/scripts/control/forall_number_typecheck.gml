% forall needs an array, string or dictionary
5 {} forall
% expect error: typecheck in 'forall'
