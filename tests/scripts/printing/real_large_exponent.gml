% very large and very small reals use an exponent
1e20 = 1.5e-10 = 1e300 = -2.5e100 =
% expect: 1e+20
% expect: 1.5e-10
% expect: 1e+300
% expect: -2.5e+100
