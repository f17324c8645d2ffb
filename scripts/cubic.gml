% cubic.gml: a simple cubic lattice frame: nodes at the cell corners, struts along the three
% axes.
%   gmlrun scripts/cubic.gml ARTEFACT [-D name=value ...] [-o DIR]
% The parameters are declared in lib/frame.gml.

% The lattice: every grid point is a node, one cell apart; struts along x, y and z.
/lattice_step 1 def
/lattice_node { pop pop pop true } def
/lattice_dirs [ (1,0,0) (0,1,0) (0,0,1) ] def

"lib/frame.gml" run
frame_run
