% amphora.gml: a 120 mm amphora with two handles, made in GML: a lathe for the body and two
% tubes swept along Bezier arcs. It is the default artefact of scripts/octet_truss.gml.
% Run alone, it writes amphora.stl into the output folder and prints its size.
"../lib/shapes.gml" run

/amphora {
  [ (22,0) (18,6) (30,18) (44,40) (46,55) (40,72) (24,90) (14,100) (13,108) (17,115) (16,119) ]
  48 lathe
  (10,0,101) (52,0,122) (37,0,73) 16 bezier 4 12 (0,1,0) sweep merge
  (-10,0,101) (-52,0,122) (-37,0,73) 16 bezier 4 12 (0,1,0) sweep merge
} def

/amphora_as_library where { pop } {
  amphora dup meshinfo
  "amphora: " print dup /triangles get 0 fixed print " triangles, " print /volume get 0 fixed print " mm3\n" print
  outdir "/amphora.stl" concat savemesh
  "wrote " print outdir "/amphora.stl" concat =
} ifelse
