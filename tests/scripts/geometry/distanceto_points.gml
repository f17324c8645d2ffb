% distanceto: the unsigned distance from a point, or from each of an array of points, to the surface.
"cube.inc" run
unitcube (0.5,0.5,3) distanceto ==
unitcube [ (0.5,0.5,0.5) (2,0.5,0.5) (4,5,0.5) ] distanceto ==
% expect: 2.0
% expect: [0.5 1.0 5.0]
