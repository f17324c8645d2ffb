% clearanceof certifies the distance from a part's surface to a mesh: a cube 2 mm from the unit
% cube clears 1.5 (certified, measured 2) but not 2.5 (the failing points are given);
% ballsholding picks the balls that hold some of those points.
"cube.inc" run
unitcube (3,0,0) translate unitcube 1.5 clearanceof dup /certified get == dup /measured_mm get == /failing get length ==
unitcube (3,0,0) translate unitcube 2.5 clearanceof dup /certified get == /failing get length 0 gt ==
[ [(3,0.5,0.5) 0.6] [(9,9,9) 1] ] balls
  unitcube (3,0,0) translate unitcube 2.5 clearanceof /failing get ballsholding length ==
% expect: true
% expect: 2.0
% expect: 0
% expect: false
% expect: true
% expect: 1
