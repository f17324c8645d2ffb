% Collatz: steps to reach 1
/steps { 0 exch { dup 1 eq { pop exit } if dup 2 mod 0 eq { 2 idiv } { 3 mul 1 add } ifelse exch 1 add exch } loop } def
1 steps = 6 steps = 27 steps =
% expect: 0
% expect: 8
% expect: 111
