% erodestruts keeps each segment clearance plus its own radius from the surface: a strut of
% radius 0.5 with clearance 0.25 ends 0.75 from the cube, like erode at 0.75; a tapered one
% (radius 0 at the cube's face to 1 at z = 5) ends where z - 1 = 0.25 + (z - 1) / 4, z = 4/3.
"cube.inc" run
[ [(0.5,0.5,1) (0.5,0.5,3) 0.5] ] lines unitcube 0.25 erodestruts
segments { aload pop exch getZ 100 mul round cvi == pop } forall
[ [(0.5,0.5,1) (0.5,0.5,5) 0 1] ] lines unitcube 0.25 erodestruts
dup segments { aload pop exch getZ 100 mul round cvi == pop } forall
radii 0 get 0 get 100 mul round cvi ==
% expect: 175
% expect: 133
% expect: 8
