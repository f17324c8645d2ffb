% a scene of named parts written as GLB loads back as one mesh with all their triangles
% args: -o /tmp/gmlrun_golden_io_glb -I {here}/../geometry
"../geometry/cube.inc" run
[ ["base" unitcube (1,0,0)] ["summit" unitcube (0,0,2) translate] ] outdir "/scene.glb" concat savescene
outdir "/scene.glb" concat loadmesh ==
% expect: -mesh:24 tris-
