% unsupported finds the places of a mesh farther than a limit from every line; feelers grows
% struts from the lines' grid nodes towards them, stopping keep short of the mesh. A unit cube
% at the centre of a 20 mm box, two struts along the box's bottom edges: the cube is farther than
% 4 mm from them; one feeler is made for its top, from a node of those struts, ending within
% reach (3 mm) of the point and at least keep (1.5 mm) off the cube.
"cube.inc" run
/cube unitcube (-0.5,-0.5,-0.5) translate def
/l [ [ (-10,-10,-6) (10,-10,-6) ] [ (-10,-10,-6) (-10,10,-6) ] ] lines def
l cube << /limit 4 /most 8 >> unsupported length 0 gt ==
l cube [ (0,0,0.5) ] << /lo (-10,-10,-10) /hi (10,10,10) /step 2 /keep 1.5 /radius 0.3 /reach 3 /within 30 >> feelers
/added get == /f exch def
f segments 0 get 1 get (0,0,0.5) dist 3 le ==
f 0.01 8 prism cube mindistance 1.45 gt ==
l cube << /limit 0 /most 8 >> unsupported
% expect: true
% expect: 1
% expect: true
% expect: true
% expect error: rangecheck in 'unsupported'
