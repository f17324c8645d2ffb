% meshinfo reports the invariants of a closed, oriented cube.
"cube.inc" run
unitcube meshinfo dup /closed get == dup /components get == dup /boundary_edges get == /oriented get ==
% expect: true
% expect: 1
% expect: 0
% expect: true
