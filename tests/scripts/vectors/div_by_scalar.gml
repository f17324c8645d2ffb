% a vector divided by a scalar; a scalar divided by a vector divides by each component
(2,4,6) 2 div == 10 (1,2,5) div ==
% expect: (1,2,3)
% expect: (10,5,2)
