% bcc.gml: a body-centred cubic lattice frame: nodes at the cell corners and centres, struts
% along the four body diagonals.
%   gmlrun scripts/bcc.gml ARTEFACT [-D name=value ...] [-o DIR]
% The parameters are declared in lib/frame.gml.

% The lattice: on a half-cell grid, nodes where i, j, k are all even or all odd.
/lattice_step 0.5 def
/lattice_node { usereg 2 mod !c 2 mod !b 2 mod !a :a :b eq :b :c eq and } def
/lattice_dirs [ (1,1,1) (1,1,-1) (1,-1,1) (-1,1,1) ] def

"lib/frame.gml" run
frame_run
