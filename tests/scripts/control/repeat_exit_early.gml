% exit leaves repeat early, keeping what the body pushed
0 1000000 {1 add dup 4 eq {exit} if} repeat =
% expect: 4
