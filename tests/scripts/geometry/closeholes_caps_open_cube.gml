% closeholes caps the open top of a cube: one loop, closed afterwards, the cube's volume.
"cube.inc" run
/opencube {
  [ (0,0,0) (1,0,0) (1,1,0) (0,1,0) (0,0,1) (1,0,1) (1,1,1) (0,1,1) ]
  [ [0 2 1] [0 3 2] [0 1 5] [0 5 4] [3 7 6] [3 6 2] [0 4 7] [0 7 3] [1 2 6] [1 6 5] ]
  meshfrom
} def
opencube meshinfo /closed get ==
opencube closeholes dup /loops get == dup /cap_area_mm2 get == /ambiguous get ==
dup meshinfo /closed get == meshinfo /volume get 1e-9 add 1000 mul round 1000 div ==
unitcube closeholes /loops get == length ==
% expect: false
% expect: 1
% expect: 1.0
% expect: false
% expect: true
% expect: 1.0
% expect: 0
% expect: 12
