% An unknown unit is refused with the list of known ones.
"cube.inc" run
unitcube "furlong" scaleunits
% expect error: rangecheck in 'scaleunits'
% expect stderr: use mm, cm, m or in
