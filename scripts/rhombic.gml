% rhombic.gml: the rhombic dodecahedral honeycomb (the cells of the FCC lattice): the edges from
% each of the cell's eight tetrahedral sites to its four octahedral neighbours (edge midpoints and
% the centre), a unit cell tiled over the box.
%   gmlrun scripts/rhombic.gml ARTEFACT [-D name=value ...] [-o DIR]   (or scripts/lattice.gml -D lattice=rhombic)
% The parameters (cell, radius, clearance, ...) are declared in lib/frame.gml.

/cell 14 default
"lib/cells.gml" run
/lattice_cell cell_rhombic def
"lib/frame.gml" run
frame_run
