% vectors are equal when their components are; a 2D vector never equals a 3D one
(1,2,3) (1,2,3) eq = (1,2,3) (1,2,4) eq = (1,2) (1,2,0) eq = (1,2) (1.0,2.0) eq =
% expect: true
% expect: false
% expect: false
% expect: true
