% fcc.gml: a face-centred cubic lattice (FCC): in each cell, the half face diagonals from the
% corners to the face centres (its 12 face diagonals, crossing there), a unit cell tiled over the box.
%   gmlrun scripts/fcc.gml ARTEFACT [-D name=value ...] [-o DIR]   (or scripts/lattice.gml -D lattice=fcc)
% The parameters (cell, radius, clearance, ...) are declared in lib/frame.gml.

"lib/cells.gml" run
/lattice_cell cell_fcc def
"lib/frame.gml" run
frame_run
