% greatest common divisor (Euclid, iterative and recursive) and least common multiple
/gcd { { dup 0 eq { pop exit } if exch 1 index mod } loop abs } def
/gcdr { dup 0 eq { pop abs } { exch 1 index mod gcdr } ifelse } def
/lcm { 2 copy mul abs 3 1 roll gcd idiv } def
48 18 gcd == 18 48 gcd == 17 5 gcd == 0 9 gcd == 9 0 gcd == 100 75 gcd ==
48 18 gcdr == 1071 462 gcdr == -12 18 gcd ==
4 6 lcm == 21 6 lcm == 7 13 lcm ==
% lcm of 1..20
1 1 1 20 { lcm } for ==
% gcd table
[ 1 1 6 { /a exch def [ 1 1 6 { a gcd } for ] } for ] ==
% reduce fractions
/reduce { 2 copy gcd dup 3 1 roll idiv 3 1 roll idiv exch } def
84 126 reduce pstack clear
