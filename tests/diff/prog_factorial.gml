% factorial: recursive, iterative, and in reals
/fact { dup 1 le { pop 1 } { dup 1 sub fact mul } ifelse } def
0 1 20 { fact == } for
/facti { 1 exch 1 1 3 -1 roll { mul } for } def
[ 0 1 15 { facti } for ] ==
/factr { dup 1 le { pop 1.0 } { dup 1 sub factr mul } ifelse } def
10 factr == 25 factr == 30 factr 25 factr div ==
20 fact 19 fact idiv ==
