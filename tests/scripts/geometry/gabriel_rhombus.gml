% gabriel: the edges whose diametral ball holds no other point. In the rhombus the four sides and
% the short diagonal are; the long diagonal's ball holds the other two corners.
[ (0,0,0) (2,0,0) (1,0.5,0) (1,-0.5,0) ] 5 gabriel segments length ==
[ (0,0,0) (2,0,0) (1,0.5,0) (1,-0.5,0) ] 1.05 gabriel segments length ==
% expect: 5
% expect: 1
