% A demoulding shadow pair built for each new distance is charged (a step per 16 grid cells):
% before, a loop of demould with a changing distance built a fresh shadow each step.
% args: --max-steps 100000
usereg
[ [ (0,0,0) (0,0,30) ] ] lines 5 64 prism !m
[ 0 1 99 { !i [ :i 0.3 mul -5 5 vector3 :i 0.3 mul 70 5 vector3 ] } for ] lines !l
0 { 1 add dup :l :m (0,0,1) 4 -1 roll 1000 div 0.01 add demould pop pop } loop
% expect error: limitcheck
% expect stderr: --max-steps=100000
