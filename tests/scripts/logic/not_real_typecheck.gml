% not of a real is a typecheck
1.5 not
% expect error: typecheck in 'not'
