% a vector times a scalar scales it, either way round
(1,2,3) 2 mul == 2 (1,2,3) mul == (1,-2) 0.5 mul ==
% expect: (2,4,6)
% expect: (2,4,6)
% expect: (0.5,-1)
