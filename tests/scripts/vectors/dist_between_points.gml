% dist is the distance between two points
(0,0,0) (1,2,2) dist = (1,1) (4,5) dist = (1,2,3) dup dist =
% expect: 3.0
% expect: 5.0
% expect: 0.0
