% foam.gml: a seeded stochastic foam: one random point near each node of the cell grid (within
% 0.15 of a cell each way, -D jitter=; from -D seed=N), joined by their Gabriel graph (the Delaunay
% edges whose diametral ball holds no other point): GML code that makes segments, lattice_make.
% (A jitter of 0.5 gave struts meeting at angles too acute for solidify on the mug and the pig.)
%   gmlrun scripts/foam.gml ARTEFACT [-D name=value ...] [-o DIR]   (or scripts/lattice.gml -D lattice=foam)
% The parameters (cell, radius, clearance, ...) are declared in lib/frame.gml.

/seed 1 default          % the random points' seed (the same seed, the same foam)
/jitter 0.3 default      % how far each point may lie from its grid node, as a fraction of the cell (each way: half)
/lattice_make {
  usereg !F
  seed srand
  :F /lo get !lo  :F /cell get !c  :F /ncell get !n
  /rnd { rand 2147483646 div 0.5 sub jitter mul } def
  [ 0 1 :n getX cvi { !i 0 1 :n getY cvi { !j 0 1 :n getZ cvi { !k
      :lo :i rnd add :j rnd add :k rnd add vector3 :c mul add
  } for } for } for ] :c 2 mul gabriel
} def
"lib/frame.gml" run
frame_run
