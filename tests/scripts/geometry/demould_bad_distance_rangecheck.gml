% demould refuses a negative distance and a zero direction.
"cube.inc" run
{ [ [(0,0,2) (1,0,2)] ] lines unitcube (0,0,1) -1 demould } stopped { $error /errorname get == } if clear
{ [ [(0,0,2) (1,0,2)] ] lines unitcube (0,0,0) 1 demould } stopped { $error /errorname get == } if
% expect: /rangecheck
% expect: /rangecheck
