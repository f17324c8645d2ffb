% test_cube.gml: the paper's Figure 9 experiment: a 5 cm octet-truss cube printed at strut
% thicknesses (diameters) of 1.0, 1.5, 2.0, 2.5 and 3.0 mm, one STL each, and a table of
% thickness, fill %, mass and cost like the paper's Table 1.
%   gmlrun scripts/test_cube.gml [-D cell=10] [-D size=50] [-o DIR]

/size 50 default         % side of the cube, mm
/cell 10 default         % cell size, mm
/sides 8 default         % sides of each strut's polygon
/density 1.3 default     % g/cm3 (the paper's)
/price 0.166 default     % per gram (the paper's)

"lib/frame.gml" run
size 0 gt "size must be positive (-D size=...)" frame_need
cell 0 gt "cell must be positive (-D cell=...)" frame_need
sides 3 ge sides 64 le and "sides must be 3 to 64 (-D sides=...)" frame_need

/lattice_step 0.5 def
/lattice_node { add add 2 mod 0 eq } def
/lattice_dirs [ (1,1,0) (1,-1,0) (1,0,1) (1,0,-1) (0,1,1) (0,1,-1) ] def

{
  usereg
  size cell div round cvi dup 1 lt { pop 1 } if !n        % whole cells along each side
  size :n div !c
  (0,0,0) !lo  size size size vector3 !hi
  :c lattice_step mul !h
  :n :n :n vector3 lattice_step div !N
  [ lattice_dirs { :lo :h :N 4 -1 roll frame_line_starts } forall ] :lo :hi clip !lines
  "octet test cube: " print size 0 fixed print " mm, " print :n 0 fixed print " cells of " print :c 2 fixed print " mm, " print
  :lines length 0 fixed print " lattice lines\n" print
  "  thickness mm   fill %    mass g     cost   file\n" print
  [ 1.0 1.5 2.0 2.5 3.0 ] { !t
    :lines :t 2 div sides solidify !m
    outdir "/test_cube_" concat :t 1 fixed concat "mm.stl" concat !file
    :m :file savemesh
    :m volume !vol
    :vol density mul 1000 div !mass
    "  " print :t 1 fixed 12 frame_pad print
    :vol size size size mul mul div 100 mul 2 fixed 9 frame_pad print
    :mass 2 fixed 10 frame_pad print
    :mass price mul 2 fixed 9 frame_pad print "   " print :file print "\n" print
  } forall
} exec
