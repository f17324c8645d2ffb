% bccz.gml: a body-centred cubic lattice with struts along z (BCCz): the half body diagonals from
% each cell's corners to its centre and the cell's four edges along z, a unit cell tiled over the box.
%   gmlrun scripts/bccz.gml ARTEFACT [-D name=value ...] [-o DIR]   (or scripts/lattice.gml -D lattice=bccz)
% The parameters (cell, radius, clearance, ...) are declared in lib/frame.gml.

"lib/cells.gml" run
/lattice_cell cell_bccz def
"lib/frame.gml" run
frame_run
