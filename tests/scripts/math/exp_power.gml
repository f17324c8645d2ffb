% base exponent exp raises base to exponent, as a real
2 10 exp = 2 0.5 exp = 2 -1 exp = 9 0.5 exp = 2 3 exp type = -2 3 exp =
% expect: 1024.0
% expect: 1.41421356237
% expect: 0.5
% expect: 3.0
% expect: realtype
% expect: -8.0
