% reals print with up to 12 significant digits
1 3 div = 2 3 div = 100 3 div = 3.14159265358979 = 1e-5 =
% expect: 0.333333333333
% expect: 0.666666666667
% expect: 33.3333333333
% expect: 3.14159265359
% expect: 1e-05
