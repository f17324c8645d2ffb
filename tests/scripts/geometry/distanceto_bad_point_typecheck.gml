% distanceto takes a point or an array of points; anything else in the array is refused.
"cube.inc" run
unitcube [ (0,0,0) 1 ] distanceto
% expect error: typecheck in 'distanceto'
% expect stderr: element 1 must be a point
