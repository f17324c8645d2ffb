% frame.gml: the shared frame-building library (Sa et al., VAST 2012). A lattice script sets
% its parameters and three lattice settings, then calls frame_run:
%   lattice_dirs  an array of integer (i,j,k) strut directions, in node-grid steps
%   lattice_node  a procedure i j k -> bool: is grid point (i,j,k) a node?
%   lattice_step  the node-grid step as a fraction of the cell (1 for cubic, 0.5 for FCC/BCC)
% frame_run then: box around the artefact with margin, whole cells, rays from the box faces
% along each direction (each lattice line once), clip, carve, erode, split, struts, and writes
% STEM_base.stl, STEM_summit.stl, STEM_frame.glb and STEM_report.json into outdir.

"shapes.gml" run

% The first node of every lattice line along d: the nodes whose predecessor (node - d) lies
% outside the grid, i.e. those on the box faces that d enters through.
% lo h N d -> rays appended to the array under construction (called inside [ ])
/frame_line_starts {
  usereg !d !N !h !lo
  [ 0 1 2 { !a :d [:d getX :d getY :d getZ] :a get 0 ne } for ] !moves
  0 1 :N getX cvi { !i 0 1 :N getY cvi { !j 0 1 :N getZ cvi { !k
    % first on its line: stepping back leaves the grid
    :i :d getX cvi sub dup 0 lt exch :N getX gt or
    :j :d getY cvi sub dup 0 lt exch :N getY gt or or
    :k :d getZ cvi sub dup 0 lt exch :N getZ gt or or
    { :i :j :k lattice_node { :lo :i :j :k vector3 :h mul add  :d :h mul ray } if } if
  } for } for } for
} def

% The octet script's whole job, driven by the parameters in the current dictionary.
/frame_run {
  usereg
  realtime !t0
  % --- the artefact, in millimetres
  artefact null eq {
    /amphora_as_library true def "../examples/amphora.gml" run amphora "amphora" "(built-in amphora)"
  } {
    artefact loadmesh artefact pathstem artefact
  } ifelse !path !stem
  units scaleunits !mesh
  :mesh bbox !amax !amin
  :amax :amin sub !asize
  :asize getX :asize getY max :asize getZ max !across
  :across 5 lt :across 3000 gt or {
    "the artefact is " :across 1 fixed concat " mm across, which looks like the wrong units; set -D units=mm, cm, m or in" concat warn
  } if
  % --- parameters that must make sense
  radius 0 le { "radius must be positive" warn stop } if
  clearance 0 lt { "clearance must be 0 or more" warn stop } if
  % --- the box: artefact plus margin, grown to whole cells
  :amin margin sub !lo0  :amax margin add !hi0
  :hi0 :lo0 sub !bsize
  cells 0 gt { :bsize getX :bsize getY max :bsize getZ max cells div } { cell } ifelse !c
  :c 0 le { "cell must be positive" warn stop } if
  :bsize getX :c div 1e-9 sub ceiling cvi
  :bsize getY :c div 1e-9 sub ceiling cvi
  :bsize getZ :c div 1e-9 sub ceiling cvi vector3 !ncell
  :lo0 :hi0 add 0.5 mul !centre
  :centre :ncell :c mul 0.5 mul sub !lo
  :centre :ncell :c mul 0.5 mul add !hi
  :c lattice_step mul !h
  :ncell lattice_step div !N
  % --- 1 rays from the box faces, 2 clipped to the box
  [ lattice_dirs { :lo :h :N 4 -1 roll frame_line_starts } forall ] !rays
  :rays :lo :hi clip !lines
  % --- 3 carved by the artefact, 4 eroded for clearance
  :lines :mesh carve  :mesh radius clearance add erode !kept
  % --- 5 split by a plane across split_axis at split_at (a fraction of the artefact's extent)
  << /x (1,0,0) /y (0,1,0) /z (0,0,1) >> split_axis cvn get !n
  :amin :asize :n mul split_at mul :n mul add !p
  :kept :p :n plane split !above !below
  :below length 0 eq :above length 0 eq or {
    "split_at " split_at 2 fixed concat " leaves a half with no struts; choose a value between 0 and 1" concat warn stop
  } if
  % --- 6 struts
  :below radius sides prism !base
  :above radius sides prism !summit
  % --- 7 files and the report
  outdir "/" concat :stem concat !prefix
  [ [ "base" :base :below ] [ "summit" :summit :above ] ] !halves
  [ :halves { aload pop !segs !m !name
      :prefix "_" concat :name concat ".stl" concat !file
      :m :file savemesh
      :segs radius sides unionvolume !uv
      :m bbox exch sub dup getX exch dup getY exch getZ mul mul !boxvol
      :uv /volume get !vol
      :vol density mul 1000 div !mass
      << /name :name /file :file /triangles :m length /volume_mm3 :vol
         /volume_method "union of the overlapping prisms: exact prism volumes minus their overlap, integrated by parallel rays"
         /volume_error_mm3 :uv /error get /ray_spacing_mm :uv /spacing get
         /fill_fraction :vol :boxvol div /mass_g :mass /cost :mass price mul /struts :segs length
         /min_clearance_mm :m :mesh mindistance >>
  } forall ] !parts
  [ [ "base" :base (0.85,0.55,0.2) ] [ "summit" :summit (0.2,0.5,0.85) ] [ "artefact" :mesh (0.9,0.9,0.85) ] ]
    :prefix "_frame.glb" concat savescene
  :parts 0 get /min_clearance_mm get :parts 1 get /min_clearance_mm get min !clear
  << /artefact << /path :path /triangles :mesh length /bbox_mm [ :amin :amax ] >>
     /parameters frame_parameters
     /parts :parts
     /struts :below length :above length add
     /min_clearance_mm :clear
     /split << /point :p /normal :n >>
     /cells_per_axis :ncell  /cell_mm :c
     /seconds realtime :t0 sub 1000 div
  >> dup !report :prefix "_report.json" concat writejson
  % --- the table
  "frame for " print :path print "  (" print :stem print ")\n" print
  "  part      struts   triangles   volume mm3   fill %   mass g    cost\n" print
  :parts { !q
    "  " print :q /name get print :q /name get length 8 exch sub { " " print } repeat
    :q /struts get 0 fixed 8 frame_pad print
    :q /triangles get 0 fixed 12 frame_pad print
    :q /volume_mm3 get 0 fixed 13 frame_pad print
    :q /fill_fraction get 100 mul 2 fixed 9 frame_pad print
    :q /mass_g get 2 fixed 9 frame_pad print
    :q /cost get 2 fixed 8 frame_pad print "\n" print
  } forall
  "  min clearance " print :clear 3 fixed print " mm, " print
  :report /seconds get 2 fixed print " s; wrote " print :prefix print "_{base,summit}.stl, _frame.glb, _report.json\n" print
} def

% string width frame_pad -> string padded on the left to width
/frame_pad {
  usereg !w !s
  :w :s length sub dup 0 gt { string 0 1 2 index length 1 sub { 1 index exch 32 put } for :s concat } { pop :s } ifelse
} def
