% div always gives a real, also for integers that divide evenly
6 3 div dup = type = 7 2 div = -1 4 div =
% expect: 2.0
% expect: realtype
% expect: 3.5
% expect: -0.25
