% cells.gml: building unit cells for frame.gml's lattice_cell: point sets in cell coordinates
% ([0,1]^3) and struts between them. Loaded by the catalogue's scripts.

% [points] [points] len cell_bonds -> lines: a strut from each point of the first set to each of
% the second at distance len (to 1e-6), each pair once.
/cell_bonds {
  usereg !len !B !A
  [ 0 1 :A length 1 sub { !i :A :i get !p
      0 1 :B length 1 sub { !j :B :j get !q
        % a pair that is in both sets (A = B) is taken from its lower index only
        :p :q dist :len sub abs 1e-6 lt  :A :B eq { :j :i gt } { true } ifelse and { [ :p :q ] } if
      } for } for ] lines
} def

% the cell's 8 corners, its 6 face centres, its 12 edge midpoints and its centre
/cell_corners [ 0 1 1 { !x 0 1 1 { !y 0 1 1 { !z :x :y :z vector3 } for } for } for ] def
/cell_faces [ (0.5,0.5,0) (0.5,0.5,1) (0.5,0,0.5) (0.5,1,0.5) (0,0.5,0.5) (1,0.5,0.5) ] def
/cell_edges [ 0 1 1 { !a 0 1 1 { !b 0.5 :a :b vector3 :a 0.5 :b vector3 :a :b 0.5 vector3 } for } for ] def
/cell_centre [ (0.5,0.5,0.5) ] def
% the eight tetrahedral sites (1/4 or 3/4 on each axis), and the four of them the diamond uses
/cell_tetra [ 0.25 0.5 0.75 { !x 0.25 0.5 0.75 { !y 0.25 0.5 0.75 { !z :x :y :z vector3 } for } for } for ] def
/cell_tetra4 [ (0.25,0.25,0.25) (0.75,0.75,0.25) (0.75,0.25,0.75) (0.25,0.75,0.75) ] def

% The unit cells of the catalogue, as lines in cell coordinates.
% cubic: the 12 edges; BCC: the 8 half body diagonals to the centre; BCCz: BCC and the 4 edges
% along z; FCC: the 24 half face diagonals to the face centres; octet: FCC and the 12 struts
% between neighbouring face centres (the octahedron inside).
/cell_cubic { cell_corners cell_corners 1 cell_bonds } def
/cell_bcc { cell_corners cell_centre 3 sqrt 2 div cell_bonds } def
/cell_bccz { cell_bcc [ cell_corners { !p [ :p getX :p getY 0 vector3 :p getX :p getY 1 vector3 ] } forall ] dup length 2 idiv 0 exch getinterval lines joinlines } def
/cell_fcc { cell_corners cell_faces 2 sqrt 2 div cell_bonds } def
/cell_octet { cell_fcc cell_faces cell_faces 2 sqrt 2 div cell_bonds joinlines } def
% Kelvin: the 36 edges of the truncated octahedron centred in the cell (its square faces on the
% cell's faces); with its neighbours' it is the Kelvin foam (the edges of a body-centred packing).
/cell_kelvin {
  [ [ (0,0.25,0.5) (0,0.25,-0.5) (0,-0.25,0.5) (0,-0.25,-0.5) ] { !v
      :v (0.5,0.5,0.5) add  :v getY :v getZ :v getX vector3 (0.5,0.5,0.5) add  :v getZ :v getX :v getY vector3 (0.5,0.5,0.5) add
      :v getX :v getZ :v getY vector3 (0.5,0.5,0.5) add  :v getY :v getX :v getZ vector3 (0.5,0.5,0.5) add  :v getZ :v getY :v getX vector3 (0.5,0.5,0.5) add
  } forall ] !vs
  :vs :vs 2 sqrt 4 div cell_bonds
} def
% diamond: each of four tetrahedral sites bonded to its four FCC neighbours (corners and faces)
/cell_diamond { cell_tetra4 [ cell_corners aload pop cell_faces aload pop ] 3 sqrt 4 div cell_bonds } def
% rhombic dodecahedron: the honeycomb of the FCC lattice's cells: each of the eight tetrahedral
% sites bonded to its four octahedral neighbours (edge midpoints and the centre)
/cell_rhombic { cell_tetra [ cell_edges aload pop cell_centre aload pop ] 3 sqrt 4 div cell_bonds } def
