% support: the length of centre line within reach of the surface.
"cube.inc" run
/l [ [(0,0,2) (1,0,2)] [(0,0,5) (1,0,5)] ] lines def
l unitcube 1.5 support 100 mul round 100 div ==
l unitcube 5 support 100 mul round 100 div ==
l unitcube 0.5 support ==
% expect: 1.0
% expect: 2.0
% expect: 0.0
