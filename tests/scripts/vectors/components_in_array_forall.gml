% summing a list of vectors
(0,0,0) [(1,0,0) (0,2,0) (0,0,3)] {add} forall ==
% expect: (1,2,3)
