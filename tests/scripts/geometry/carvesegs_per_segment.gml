% carvesegs carves each segment on its own: a bond inside the artefact goes, one that crosses is
% cut at the surface, and one between two parts stays (carve, the paper's rule for whole lines,
% removes everything between a line's first and last hit).
"cube.inc" run
unitcube unitcube (3,0,0) translate merge !two
[ [(0.2,0.5,0.5) (0.8,0.5,0.5)] [(0.5,0.5,0.5) (0.5,0.5,3)] [(1.5,0.5,0.5) (2.5,0.5,0.5)] ] lines !bonds
:bonds :two carvesegs segments ==
:bonds :two carve segments length ==
% expect: [[(0.5,0.5,1) (0.5,0.5,3)] [(1.5,0.5,0.5) (2.5,0.5,0.5)]]
% expect: 1
