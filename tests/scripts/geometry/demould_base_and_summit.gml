% demould: a strut over the cube blocks lifting it out of the base (dir -z), one under it
% blocks lowering the summit off (dir +z); struts beside it, 3 mm away, block neither.
"cube.inc" run
/cube10 { unitcube 10 scale } def
/over [ [(5,5,12) (5,5,20)] ] lines def
/under [ [(5,5,-20) (5,5,-12)] ] lines def
/beside [ [(13,5,-20) (13,5,20)] ] lines def
over cube10 (0,0,-1) 1.75 demould /removed get == length ==
under cube10 (0,0,-1) 1.75 demould pop length ==
under cube10 (0,0,1) 1.75 demould /removed get == length ==
beside cube10 (0,0,1) 1.75 demould /trimmed get == length ==
% a strut through the plane of the top face, 1 mm beside the cube: only the part above the
% cube's bottom minus d survives for the base
[ [(11,5,-5) (11,5,15)] ] lines cube10 (0,0,-1) 1.75 demould pop segments 0 get 1 get getZ -1.75 lt ==
% expect: 1
% expect: 0
% expect: 1
% expect: 1
% expect: 0
% expect: 0
% expect: 1
% expect: true
