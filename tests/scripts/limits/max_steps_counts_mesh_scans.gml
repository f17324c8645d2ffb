% Operators that walk a whole mesh or set of lines (bbox, volume, keepconnected, a new mesh or
% scene) charge for it: a loop of bbox on 51 000 points ran minutes within 100 000 steps.
% args: --max-steps 100000
usereg
[ 0 1 19 { !i 0 1 19 { !j [ :i 3 mul :j 3 mul 0 vector3 :i 3 mul :j 3 mul 30 vector3 ] } for } for ] lines 1 64 prism !m
{ :m bbox pop pop :m volume pop :m (1,0,0) translate meshscene pop } loop
% expect error: limitcheck
% expect stderr: --max-steps=100000
