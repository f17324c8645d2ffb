% diamond.gml: the diamond lattice: each node bonded to four neighbours along the body diagonals
% (tetrahedral sites to the FCC corners and face centres, bonds sqrt(3)/4 of a cell long), a unit
% cell tiled over the box. Its bonds stop at every other node, unlike the paper's whole lines.
%   gmlrun scripts/diamond.gml ARTEFACT [-D name=value ...] [-o DIR]   (or scripts/lattice.gml -D lattice=diamond)
% The parameters (cell, radius, clearance, ...) are declared in lib/frame.gml.

/cell 14 default
"lib/cells.gml" run
/lattice_cell cell_diamond def
"lib/frame.gml" run
frame_run
