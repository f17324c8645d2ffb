% failingballs keeps the node balls nearer than R + clearance to the mesh; cutballs removes
% the parts of lines within R + extra of their centres, leaving the ends apart.
"cube.inc" run
/nodes [ [(0.5,0.5,3) 1] [(0.5,0.5,1.5) 1] ] balls def
nodes unitcube 0.2 failingballs dup length == unpack 0 get 0 get ==
nodes unitcube 1.5 failingballs length ==
[ [(0.5,0.5,1.5) (3.5,0.5,1.5)] [(0.5,-2,1.5) (0.5,3,1.5)] ] lines
  [ [(0.5,0.5,1.5) 1] ] balls 0.5 cutballs segments { { == } forall } forall
% expect: 1
% expect: (0.5,0.5,1.5)
% expect: 2
% expect: (2,0.5,1.5)
% expect: (3.5,0.5,1.5)
% expect: (0.5,-2,1.5)
% expect: (0.5,-1,1.5)
% expect: (0.5,2,1.5)
% expect: (0.5,3,1.5)
