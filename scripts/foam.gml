% foam.gml: a seeded stochastic foam: one random point near each node of the cell grid (within a
% quarter cell, from -D seed=N), joined by their Gabriel graph (the Delaunay edges whose diametral
% ball holds no other point): GML code that makes segments, as lattice_make.
%   gmlrun scripts/foam.gml ARTEFACT [-D name=value ...] [-o DIR]   (or scripts/lattice.gml -D lattice=foam)
% The parameters (cell, radius, clearance, ...) are declared in lib/frame.gml.

/seed 1 default          % the random points' seed (the same seed, the same foam)
/lattice_make {
  usereg !F
  seed srand
  :F /lo get !lo  :F /cell get !c  :F /ncell get !n
  /jitter { rand 2147483646 div 0.5 sub 0.5 mul } def
  [ 0 1 :n getX cvi { !i 0 1 :n getY cvi { !j 0 1 :n getZ cvi { !k
      :lo :i jitter add :j jitter add :k jitter add vector3 :c mul add
  } for } for } for ] :c 2 mul gabriel
} def
"lib/frame.gml" run
frame_run
