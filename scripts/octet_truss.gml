% octet_truss.gml: the paper's frame, an octet-truss lattice (FCC nodes, struts along the six
% <110> directions) around an artefact, split into base and summit.
%   gmlrun scripts/octet_truss.gml ARTEFACT [-D name=value ...] [-o DIR]
% With no artefact it frames the built-in amphora (scripts/examples/amphora.gml). The parameters
% (cell, radius, clearance, ...) are declared in lib/frame.gml.

% The lattice: FCC nodes on a half-cell grid (i+j+k even), struts to the 12 nearest neighbours,
% as whole lines from the box faces (the paper's rays).
/lattice_step 0.5 def
/lattice_node { add add 2 mod 0 eq } def
/lattice_dirs [ (1,1,0) (1,-1,0) (1,0,1) (1,0,-1) (0,1,1) (0,1,-1) ] def
"lib/frame.gml" run
frame_run
