% kelvin.gml: the Kelvin foam: the edges of truncated octahedra packed body-centred, one whole in
% each cell (its square faces on the cell faces, its 36 edges a quarter of a face diagonal long), a
% unit cell tiled over the box. Its struts are short, so the default cell is 16 mm.
%   gmlrun scripts/kelvin.gml ARTEFACT [-D name=value ...] [-o DIR]   (or scripts/lattice.gml -D lattice=kelvin)
% The parameters (cell, radius, clearance, ...) are declared in lib/frame.gml.

/cell 16 default
"lib/cells.gml" run
/lattice_cell cell_kelvin def
"lib/frame.gml" run
frame_run
