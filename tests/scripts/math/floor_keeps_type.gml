% floor rounds down
3.7 floor = -3.2 floor = 4 floor dup = type =
% expect: 3.0
% expect: -4.0
% expect: 4
% expect: integertype
