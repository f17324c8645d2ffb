% abs of a vector is its length
(3,4) abs = (1,2,2) abs = (0,0,0) abs =
% expect: 5.0
% expect: 3.0
% expect: 0.0
