% Geometry operators charge --max-steps for their work (a step per ~1 us: Embree's scene built,
% the queries answered, the samples taken), so a loop of them ends at the limit. Before, each
% was one step: 100 000 steps of carve against this mesh ran for minutes.
% args: --max-steps 100000
usereg
[ 0 1 9 { !i 0 1 9 { !j [ :i 3 mul :j 3 mul 0 vector3 :i 3 mul :j 3 mul 30 vector3 ] } for } for ] lines 1 64 prism !m
[ 0 1 99 { !i 0 1 19 { !j [ :i 0.3 mul -5 :j 1.5 mul vector3 :i 0.3 mul 70 :j 1.5 mul vector3 ] } for } for ] lines !l
{ :l :m carve pop :m :m mindistance pop :l :m 0.5 erode pop } loop
% expect error: limitcheck
% expect stderr: --max-steps=100000
