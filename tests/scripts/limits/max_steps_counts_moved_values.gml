% roll, copy and aload charge a step per value they move: 200 rolls of 1000 values pass a
% limit of 100 000 steps, which 200 cheap steps would not
% args: --max-steps 100000
0 1 999 { } for
200 { 1000 1 roll } repeat
% expect error: limitcheck
% expect stderr: --max-steps=100000
