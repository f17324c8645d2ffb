% a small lattice of points built with vector3 in nested for loops, and its centroid
/pts [ 0 1 2 { /x exch def 0 1 1 { /y exch def x y 0 vector3 } for } for ] def
pts length =
(0,0,0) pts {add} forall pts length div ==
pts 5 get ==
% expect: 6
% expect: (1,0.5,0)
% expect: (2,1,0)
