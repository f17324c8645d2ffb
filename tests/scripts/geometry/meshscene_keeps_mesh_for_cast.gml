% meshscene builds the ray-casting scene ahead of time and returns the same mesh; cast then uses it
"cube.inc" run
unitcube meshscene dup == (0.5,0.5,-1) (0,0,1) ray cast ==
% expect: -mesh:12 tris-
% expect: [1.0 2.0]
