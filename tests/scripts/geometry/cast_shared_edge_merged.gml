% A ray through the diagonal edge shared by two triangles of a face reports one hit per face.
"cube.inc" run
unitcube (0.25,0.25,-1) (0,0,1) ray cast length ==
% expect: 2
