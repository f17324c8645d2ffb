% meshfrom builds a mesh; the unit cube encloses volume 1 and prints its triangle count.
"cube.inc" run
unitcube dup == volume ==
% expect: -mesh:12 tris-
% expect: 1.0
