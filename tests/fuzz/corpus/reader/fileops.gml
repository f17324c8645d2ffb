"x.stl" loadmesh "lib/frame.gml" run << /a 1 >> "r.json" writejson
