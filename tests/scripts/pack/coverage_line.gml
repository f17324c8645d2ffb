% coverage: the distance from the mesh's faces and vertices to the nearest centre line. A line
% along x at height 3 over a 10 x 10 x 1 slab (top at z = 1): every face centre lies within 3.5
% of it? no: the farthest vertex is a bottom corner, sqrt(5^2 + 3^2) = 5.831 away; the share
% within reach 2.5 is the top faces' strip near the line. coveragebands splits the triangles by
% those limits (here: 0 within 2.1, the rest farther, none past 100, none inner).
"cube.inc" run
/slab unitcube (10,10,1) scale (-5,-5,0) translate def
/l [ [ (-5,0,3) (5,0,3) ] ] lines def
l slab << /reach 2.5 /cap 50 >> coverage dup /max_mm get 1000 mul round cvi == /share get 1000 mul round cvi ==
l slab << /limits [ 2.1 100 ] >> coveragebands { length } forall == == == ==
l slab << /reach 0 /cap 50 >> coverage
% expect: 5831
% expect: 0
% expect: 0
% expect: 0
% expect: 12
% expect: 0
% expect error: rangecheck in 'coverage'
