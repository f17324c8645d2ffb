% addpin builds a pin on a flat face in the plane (a slab's top at z = 0) and a socket into
% another's bottom: both stay closed, the pin adds and the socket takes away the polygon's prism
% (32 sides, apothem 1, height 2: 32 tan(pi/32) 2 = 6.303 mm3); a pin where
% the face is too small is refused. pinsites finds keyed places on a lattice's plane, and
% nodeson which points lie on the lines.
"cube.inc" run
/base unitcube (20,20,5) scale (-10,-10,-5) translate def
/top unitcube (20,20,5) scale (-10,-10,0) translate def
base << /point (0,0,0) /out (0,0,1) /axis (0,0,1) /centre (3,2,0) /apothem 1 /height 2 /chamfer 0
        /sides 32 /socket false /margin 0.4 >> addpin /volume_mm3 get 1000 mul round cvi ==
dup meshinfo /closed get == volume base volume sub 1000 mul round cvi ==
top << /point (0,0,0) /out (0,0,-1) /axis (0,0,1) /centre (3,2,0) /apothem 1.2 /height 2.3 /chamfer 0
        /sides 32 /socket true /margin 0.4 >> addpin pop dup meshinfo /closed get == volume top volume sub 1000 mul round cvi ==
/l [ [ (-10,0,0) (10,0,0) ] ] lines def
l [ (0,0,0) (0,1,0) ] nodeson ==
base << /point (0,0,0) /out (0,0,1) /axis (0,0,1) /centre (9.5,0,0) /apothem 1 /height 2 /chamfer 0
        /sides 32 /socket false /margin 0.4 >> addpin
% expect: 6303
% expect: true
% expect: 6303
% expect: true
% expect: -10439
% expect: [true false]
% expect error: rangecheck in 'addpin'
