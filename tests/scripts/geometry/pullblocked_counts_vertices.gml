% pullblocked: the unit cube's 8 vertices cast rays along dir against a plate over it (all 8
% hit going up, none going down) and a post beside it (the 2 at y = 0, z = 1 hit going along +x).
"cube.inc" run
/plate unitcube (4,4,0.5) scale (-1.5,-1.5,2) translate def
plate unitcube (0,0,1) pullblocked ==
plate unitcube (0,0,-1) pullblocked ==
unitcube (0.1,1,2) scale (3,-0.5,0.5) translate unitcube (1,0,0) pullblocked ==
% expect: 8
% expect: 0
% expect: 2
