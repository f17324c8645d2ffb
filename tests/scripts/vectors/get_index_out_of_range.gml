% a 3D vector has indices 0..2
(1,2,3) 3 get
% expect error: rangecheck in 'get'
