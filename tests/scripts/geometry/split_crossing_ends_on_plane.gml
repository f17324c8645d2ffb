% split cuts a crossing segment exactly at the plane; below is opposite the normal.
[ [(0,0,-1) (0,0,3)] ] lines (0,0,1) (0,0,1) plane split
segments == segments ==
% expect: [[(0,0,1) (0,0,3)]]
% expect: [[(0,0,-1) (0,0,1)]]
