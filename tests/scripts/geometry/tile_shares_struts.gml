% tile copies a unit cell's struts into every cell; a strut two cells share is made once. The
% cube's 12 edges in 2 x 1 x 1 cells are 20 struts (the 4 on the shared face once), in 2 x 2 x 2
% cells 54 (3 x 3 lines of 2 struts along each axis); the body diagonal of one cell, once a cell.
[ [(0,0,0) (1,0,0)] [(0,1,0) (1,1,0)] [(0,0,1) (1,0,1)] [(0,1,1) (1,1,1)]
  [(0,0,0) (0,1,0)] [(1,0,0) (1,1,0)] [(0,0,1) (0,1,1)] [(1,0,1) (1,1,1)]
  [(0,0,0) (0,0,1)] [(1,0,0) (1,0,1)] [(0,1,0) (0,1,1)] [(1,1,0) (1,1,1)] ] lines !cube
:cube (0,0,0) (2,1,1) 10 tile segments length ==
:cube (0,0,0) (2,2,2) 10 tile segments length ==
[ [(0,0,0) (1,1,1) 0.5] ] lines (5,0,0) (3,1,1) 2 tile dup segments 2 get ==  radii 2 get ==
% expect: 20
% expect: 54
% expect: [(9,0,0) (11,2,2)]
% expect: [0.5 0.5]
