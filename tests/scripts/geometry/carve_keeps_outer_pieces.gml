% carve removes the part of a line between its first and last hit on the artefact.
"cube.inc" run
[ [(0.5,0.5,-2) (0.5,0.5,3)] ] lines unitcube carve segments ==
% expect: [[(0.5,0.5,-2) (0.5,0.5,0)] [(0.5,0.5,1) (0.5,0.5,3)]]
