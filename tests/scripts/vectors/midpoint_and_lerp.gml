% typical geometry: midpoint and linear interpolation with broadcasting
/p (0,0,0) def /q (2,4,6) def
p q add 2 div ==
p q p sub 0.25 mul add ==
% expect: (1,2,3)
% expect: (0.5,1,1.5)
