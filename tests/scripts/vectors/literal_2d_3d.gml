% (x,y) and (x,y,z) are vector literals
(1,2) == (1,2,3) == (1.5,-2,0.25) ==
% expect: (1,2)
% expect: (1,2,3)
% expect: (1.5,-2,0.25)
