% a mesh saved as binary STL loads back with the same triangles and volume
% args: -o /tmp/gmlrun_golden_io_stl -I {here}/../geometry
"../geometry/cube.inc" run
unitcube outdir "/cube.stl" concat savemesh
outdir "/cube.stl" concat loadmesh dup == volume =
% expect: -mesh:12 tris-
% expect: 1.0
