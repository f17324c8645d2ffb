% the same rolls fit in a limit that covers the values they move
% args: --max-steps 400000
0 1 999 { } for
200 { 1000 1 roll } repeat
count ==
% expect: 1000
