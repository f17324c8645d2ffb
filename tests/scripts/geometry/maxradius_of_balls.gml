% maxradius: the largest end radius of a lines set; 0 when none is set.
[ [(0,0,0) (1,0,0) 0.5 2] [(0,0,0) (0,1,0) 1] ] lines maxradius ==
[ [(0,0,0) (1,0,0)] ] lines maxradius ==
% expect: 2.0
% expect: 0.0
