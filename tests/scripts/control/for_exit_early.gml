% exit leaves the for loop at once
0 1 10 {dup 3 eq {exit} if =} for "after" =
% expect: 0
% expect: 1
% expect: 2
% expect: after
