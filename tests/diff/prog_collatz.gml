% Collatz sequence lengths
/collatz { % n -> steps to reach 1
  0 exch { dup 1 eq { pop exit } if
    dup 2 mod 0 eq { 2 idiv } { 3 mul 1 add } ifelse exch 1 add exch } loop } def
[ 1 1 30 { collatz } for ] ==
27 collatz ==
% the start below 1000 with the longest sequence
/best 0 def /bestn 0 def
1 1 999 { dup collatz dup best gt { /best exch def /bestn exch def } { pop pop } ifelse } for
bestn == best ==
% the peak value reached from 27
/peak { 0 exch { dup 1 eq { pop exit } if exch 1 index 2 copy lt { exch } if pop exch
  dup 2 mod 0 eq { 2 idiv } { 3 mul 1 add } ifelse } loop } def
27 peak ==
