% add of two integers is an integer
2 3 add dup = type =
-4 -6 add =
% expect: 5
% expect: integertype
% expect: -10
