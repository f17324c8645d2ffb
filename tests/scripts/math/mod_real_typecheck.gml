% mod takes integers only
5.5 2 mod
% expect error: typecheck in 'mod'
