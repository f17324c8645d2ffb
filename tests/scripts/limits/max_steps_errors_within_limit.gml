% the same thousand errors fit in a limit that covers them
% args: --max-steps 150000
0 0 1 999 { pop { 1 0 idiv } stopped { pop pop 1 add } if } for =
% expect: 1000
