% feelers start on a strut where no node of the grid lies on it (a T-junction), accept one whose
% axis comes within /goal of the point when none ends within /reach (counted in /near), and stay
% on their side of /side's plane. The strut runs off the box's 2 mm grid, 7 mm from the
% bottom of a unit cube: the feeler starts on it, ends within reach (3 mm) of the cube's bottom
% and at least keep (1.5 mm) off the cube; with a reach of 0.5 mm no feeler ends within it, and
% the one made comes within the 8 mm goal; with the half below z = -3.5 too, the feeler stops
% radius + 0.05 below that plane.
"cube.inc" run
/cube unitcube (-0.5,-0.5,-0.5) translate def
/l [ [ (-9.3,-5.3,-5.3) (9.3,-5.3,-5.3) ] ] lines def
/o << /lo (-10,-10,-10) /hi (10,10,10) /step 2 /keep 1.5 /radius 0.3 /reach 3 /within 30 >> def
l cube [ (0,0,-0.5) ] o feelers /added get == /f exch def
l [ f segments 0 get 0 get ] nodeson 0 get ==
f segments 0 get 1 get (0,0,-0.5) dist 3 le ==
f 0.01 8 prism cube mindistance 1.45 gt ==
o dup length dict copy dup /reach 0.5 put dup /goal 8 put /o2 exch def
l cube [ (0,0,-0.5) ] o2 feelers dup /near get == /added get == /f2 exch def
f2 segments 0 get 0 get (0,0,-0.5) dist 8 le ==
o2 dup length dict copy dup /side [ (0,0,-3.5) (0,0,1) ] put /o3 exch def
l cube [ (0,0,-0.5) ] o3 feelers pop segments 0 get 1 get getZ -3.85 le ==
l cube [ (0,0,-0.5) ] o dup length dict copy dup /side [ (0,0,-3.5) (0,0,0) ] put feelers
% expect: 1
% expect: true
% expect: true
% expect: true
% expect: 1
% expect: 1
% expect: true
% expect: true
% expect error: rangecheck in 'feelers'
