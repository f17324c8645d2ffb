% neg flips the sign and keeps the type
5 neg = -2.5 neg = 0 neg = 3 neg type =
% expect: -5
% expect: 2.5
% expect: 0
% expect: integertype
