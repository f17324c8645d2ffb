% A segment that passes the cube at 0.2 without crossing it is split around the close part.
"cube.inc" run
[ [(-2,0.5,1.2) (3,0.5,1.2)] ] lines unitcube 0.5 erode length ==
% expect: 2
