% operands the fast paths do not take (reals with integers, vectors, strings) give the general answers
/f { 1 2.5 add = (1,2) 3 mul == "ab" "ab" eq = "a" "b" lt = 2 2.0 eq = } bind def f
% expect: 3.5
% expect: (3,6)
% expect: true
% expect: true
% expect: true
