% partingplanes ranks planes by the support demoulding would keep: for a cube with a lattice
% of vertical and horizontal lines around it, every axis at 5..95% is a candidate (273), each
% a dict with axis, at, point, normal and support, best first.
"cube.inc" run
/cube10 { unitcube 10 scale } def
[ -4 2 14 { !x -4 2 14 { !y [ :x :y -4 vector3 :x :y 14 vector3 ] } for } for
  -4 2 14 { !x -4 2 14 { !z [ :x -4 :z vector3 :x 14 :z vector3 ] [ -4 :x :z vector3 14 :x :z vector3 ] } for } for ] lines
cube10 exch 1 index 1.75 erode exch 1.75 4 partingplanes
dup length == 0 get dup /support get 0 gt == dup /axis get type == /normal get type ==
% expect: 273
% expect: true
% expect: stringtype
% expect: vec3type
