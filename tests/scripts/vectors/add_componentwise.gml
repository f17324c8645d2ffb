% add adds vectors component by component
(1,2,3) (4,5,6) add == (1,2) (0.5,0.5) add ==
% expect: (5,7,9)
% expect: (1.5,2.5)
