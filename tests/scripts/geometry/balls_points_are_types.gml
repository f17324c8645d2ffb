% Balls and points are value types of their own: balls builds them from centres and radii,
% points from (x,y,z), unpack gives them back, and type, length and printing know them.
[ [(0,0,0) 1] [(1,2,3) 0.5] ] balls dup == dup type == dup length == unpack ==
[ (1,1,1) (2,2,2) ] points dup == dup type == unpack ==
[ [(0,0,0) 2] ] balls maxradius ==
% expect: -balls:2-
% expect: ballstype
% expect: 2
% expect: [[(0,0,0) 1.0] [(1,2,3) 0.5]]
% expect: -points:2-
% expect: pointstype
% expect: [(1,1,1) (2,2,2)]
% expect: 2.0
