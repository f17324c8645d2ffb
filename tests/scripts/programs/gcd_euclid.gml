% Euclid's algorithm, iterative and recursive
/gcd { { dup 0 eq { pop exit } if exch 1 index mod } loop } def
/rgcd { dup 0 eq { pop } { exch 1 index mod rgcd } ifelse } def
48 18 gcd = 1071 462 gcd = 17 5 gcd = 0 9 gcd =
48 18 rgcd = 1071 462 rgcd =
% expect: 6
% expect: 21
% expect: 1
% expect: 9
% expect: 6
% expect: 21
