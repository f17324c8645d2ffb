% cast returns every hit along a ray, sorted; through the middle of a cube there are two.
"cube.inc" run
unitcube (0.5,0.5,-1) (0,0,1) ray cast ==
% expect: [1.0 2.0]
