% mul of two vectors is their dot product, a real
(1,2,3) (4,5,6) mul dup = type = (1,0) (0,1) mul =
% expect: 32.0
% expect: realtype
% expect: 0.0
