% exit leaves forall
[1 2 3 4] {dup 3 eq {pop exit} if =} forall
% expect: 1
% expect: 2
