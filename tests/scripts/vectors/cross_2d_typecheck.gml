% cross needs 3D vectors
(1,2) (3,4) cross
% expect error: typecheck in 'cross'
