% ne is the negation of eq
1 2 ne = 1 1.0 ne = "a" "b" ne = [1] dup ne =
% expect: true
% expect: false
% expect: true
% expect: false
