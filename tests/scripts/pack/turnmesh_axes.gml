% turnmesh turns a mesh so that the axis named points up (+z), by a proper rotation: the volume
% keeps its sign (triangles keep their winding), and a box 1 x 2 x 3 stands 2 tall with up=y,
% 1 tall with up=-x; turnof gives the rotation's rows.
"cube.inc" run
/box unitcube (1,2,3) scale def
box "y" turnmesh dup volume 1000 mul round cvi == bbox exch sub ==
box "-x" turnmesh dup volume 1000 mul round cvi == bbox exch sub ==
box "-z" turnmesh bbox exch sub ==
"y" turnof ==
box "w" turnmesh
% expect: 6000
% expect: (1,3,2)
% expect: 6000
% expect: (3,2,1)
% expect: (1,2,3)
% expect: [(1,0,0) (0,0,-1) (0,1,0)]
% expect error: rangecheck in 'turnmesh'
