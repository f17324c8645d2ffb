% a scalar added to a vector is added to each component, on either side
(1,2,3) 1 add == 10 (1,2,3) add == (1,2) 0.5 add ==
% expect: (2,3,4)
% expect: (11,12,13)
% expect: (1.5,2.5)
