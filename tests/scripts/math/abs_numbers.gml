% abs of integers stays integer, of reals stays real
-5 abs = 5 abs = -2.5 abs = 0 abs = -7 abs type =
% expect: 5
% expect: 5
% expect: 2.5
% expect: 0
% expect: integertype
