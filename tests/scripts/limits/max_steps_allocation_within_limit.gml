% the same arrays fit in a limit that covers the bytes they clear (50 000 steps each)
% args: --max-steps 300000
0 5 { 100000 array length add } repeat =
% expect: 500000
