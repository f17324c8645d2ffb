% putX putY putZ give a new vector with one component replaced; the original is unchanged
/v (1,2,3) def v 9 putX == v 9 putY == v 9 putZ == v == (1,2) 5 putY ==
% expect: (9,2,3)
% expect: (1,9,3)
% expect: (1,2,9)
% expect: (1,2,3)
% expect: (1,5)
