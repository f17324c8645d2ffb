% radii gives each segment's end radii; withradius sets them all, fillradius the unset ones.
[ [(0,0,0) (1,0,0) 1 2] [(0,0,0) (0,1,0)] ] lines dup radii ==
0.5 withradius radii ==
% expect: [[1.0 2.0] [0.0 0.0]]
% expect: [[0.5 0.5] [0.5 0.5]]
[ [(0,0,0) (1,0,0) 1 0] [(0,0,0) (0,1,0)] ] lines 0.25 fillradius radii ==
% expect: [[1.0 0.25] [0.25 0.25]]
