% neg negates each component
(1,-2,3) neg == (0.5,1) neg ==
% expect: (-1,2,-3)
% expect: (-0.5,-1)
