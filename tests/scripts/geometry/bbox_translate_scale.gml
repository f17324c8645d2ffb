% bbox, translate and scale act on meshes.
"cube.inc" run
unitcube (1,2,3) translate 2 scale bbox == ==
% expect: (4,6,8)
% expect: (2,4,6)
