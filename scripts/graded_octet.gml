% graded_octet.gml: the octet truss as a unit cell (the paper's lattice, node to node), its struts
% graded by a field: radius where they bear the artefact, thinning to 40 % of it over 1.5 cells
% away from it. The report gives its mass beside the uniform lattice's at the contact radius.
%   gmlrun scripts/graded_octet.gml ARTEFACT [-D name=value ...] [-o DIR]   (or scripts/lattice.gml -D lattice=graded_octet)
% The parameters (cell, radius, clearance, ...) are declared in lib/frame.gml.

"lib/cells.gml" run
/lattice_cell cell_octet def
% point distance -> the radius at that strut end: radius up to a quarter cell beyond the contact
% distance (radius + clearance), then linearly down to 0.4 radius over 1.5 cells
/lattice_field {
  usereg !dist !p
  radius clearance add frame /cell get 0.25 mul add !near
  :dist :near sub frame /cell get 1.5 mul div 0 max 1 min !t
  radius 1 0.6 :t mul sub mul
} def
"lib/frame.gml" run
frame_run
