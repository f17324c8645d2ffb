% sub subtracts component by component
(4,5,6) (1,2,3) sub == (1,1) (2,3) sub ==
% expect: (3,3,3)
% expect: (-1,-2)
