% diamond.gml: the diamond lattice: each node bonded to four neighbours along the body diagonals
% (tetrahedral sites to the FCC corners and face centres, bonds sqrt(3)/4 of a cell long), a unit
% cell tiled over the box. Its bonds stop at every other node, unlike the paper's whole lines.
%   gmlrun scripts/diamond.gml ARTEFACT [-D name=value ...] [-o DIR]   (or scripts/lattice.gml -D lattice=diamond)
% The parameters (cell, radius, clearance, ...) are declared in lib/frame.gml.

/cell 14 default
% No registration pins by default: the pads that carry them meet the diamond's diagonal bonds at
% angles solidify cannot join yet (88 separate parts a half on the amphora with pins=3); -D pins=3
% asks for them anyway.
/pins 0 default
"lib/cells.gml" run
/lattice_cell cell_diamond def
"lib/frame.gml" run
frame_run
