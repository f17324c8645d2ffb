% dot of two vectors of one size
(1,2,3) (4,5,6) dot = (1,2) (3,4) dot = (1,0,0) (0,1,0) dot =
% expect: 32.0
% expect: 11.0
% expect: 0.0
