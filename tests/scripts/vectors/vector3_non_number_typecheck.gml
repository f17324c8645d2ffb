% vector3 takes three numbers
1 2 "3" vector3
% expect error: typecheck in 'vector3'
