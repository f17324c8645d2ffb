% null cannot be a key
5 dict null 1 put
% expect error: typecheck in 'put'
