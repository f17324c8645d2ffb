% vector literals allow spaces after commas and any number syntax
(1, 2, 3) == (1e2,-.5,+3) == ( 4 ,5) ==
% expect: (1,2,3)
% expect: (100,-0.5,3)
% expect: (4,5)
