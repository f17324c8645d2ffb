% with integer init and increment the counter stays an integer even if the limit is real
% (as Ghostscript: 1 1 2.0 {type =} for prints integertype twice)
1 1 2.0 {type =} for 0 1 2.5 {=} for
% expect: integertype
% expect: integertype
% expect: 0
% expect: 1
% expect: 2
