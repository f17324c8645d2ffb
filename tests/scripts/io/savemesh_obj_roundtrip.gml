% the same through OBJ
% args: -o /tmp/gmlrun_golden_io_obj -I {here}/../geometry
"../geometry/cube.inc" run
unitcube (2,0,0) translate outdir "/cube.obj" concat savemesh
outdir "/cube.obj" concat loadmesh dup meshinfo /triangles get = bbox == ==
% expect: 12
% expect: (3,1,1)
% expect: (2,0,0)
