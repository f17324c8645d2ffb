% footprint: the area of the convex hull (in xy) of the vertices within the band of the lowest z,
% what a mesh stands on: a 2 x 3 box stands on 6 mm2; turned on its side (up=x), on 3 x 1.
"cube.inc" run
/box unitcube (2,3,1) scale def
box 0.01 footprint 1000 mul round cvi ==
box "x" turnmesh 0.01 footprint 1000 mul round cvi ==
box -1 footprint
% expect: 6000
% expect: 3000
% expect error: rangecheck in 'footprint'
