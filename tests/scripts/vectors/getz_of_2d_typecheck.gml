% a 2D vector has no z
(1,2) getZ
% expect error: typecheck in 'getZ'
