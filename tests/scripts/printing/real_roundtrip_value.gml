% printed reals keep 12 digits: 0.1 + 0.2 prints 0.3
0.1 0.2 add = 1 7 div =
% expect: 0.3
% expect: 0.142857142857
