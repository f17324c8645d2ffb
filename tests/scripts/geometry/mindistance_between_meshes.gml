% mindistance measures from one mesh's surface samples to another's surface.
"cube.inc" run
unitcube (3,0,0) translate unitcube mindistance ==
% expect: 2.0
