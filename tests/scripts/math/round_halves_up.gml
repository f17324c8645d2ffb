% round goes to the nearest integer; halves go up (toward +infinity), as in PostScript
2.5 round = -2.5 round = 3.49 round = 3.5 round = -3.51 round = 7 round =
% expect: 3.0
% expect: -2.0
% expect: 3.0
% expect: 4.0
% expect: -4.0
% expect: 7
