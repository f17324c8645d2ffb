% cross product of 3D vectors, right-handed
(1,0,0) (0,1,0) cross == (0,1,0) (1,0,0) cross == (1,2,3) (4,5,6) cross ==
% expect: (0,0,1)
% expect: (0,0,-1)
% expect: (-3,6,-3)
