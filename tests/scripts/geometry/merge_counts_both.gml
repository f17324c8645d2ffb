% merge puts two meshes together; a moved copy doubles the triangles and the volume.
"cube.inc" run
unitcube unitcube (3,0,0) translate merge dup length == meshinfo /components get ==
% expect: 24
% expect: 2
