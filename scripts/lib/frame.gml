% frame.gml: the shared frame-building library (Sa et al., VAST 2012). A lattice script sets
% its parameters and three lattice settings, then calls frame_run:
%   lattice_dirs  an array of integer (i,j,k) strut directions, in node-grid steps
%   lattice_node  a procedure i j k -> bool: is grid point (i,j,k) a node?
%   lattice_step  the node-grid step as a fraction of the cell (1 for cubic, 0.5 for FCC/BCC)
% frame_run then: box around the artefact with margin, whole cells, rays from the box faces
% along each direction (each lattice line once), clip, carve, erode, split, struts (each half
% then cut at the parting plane, so neither reaches past it), and writes STEM_base.stl,
% STEM_summit.stl, STEM_frame.glb, STEM_frame.3mf, STEM_preview.png, STEM_report.json and
% STEM_report.html into outdir.

% Parameters the lattice script did not declare take the octet's values (the README's example
% declares none), declared with default so that -D sets them.
/frame_defaults [ /cell 10 /cells 0 /radius 0.75 /sides 8 /joints "solidify" /clearance 1 /margin 5
  /split_axis "z" /split_at 0.5 /units "mm" /size 0 /density 1.3 /price 0.166 ] def
0 2 frame_defaults length 1 sub { frame_defaults exch 2 getinterval aload pop 1 index where { pop pop pop } { default } ifelse } for
/frame_parameters where { pop } { /frame_parameters << 0 2 frame_defaults length 1 sub { frame_defaults exch get dup load } for >> def } ifelse

"shapes.gml" run
"pack.gml" run

% The first node of every lattice line along d: the nodes whose predecessor (node - d) lies
% outside the grid. They lie on the box faces that d enters through, so only those faces are
% visited (a node on two such faces is taken once, on the first).
% lo h N d frame_line_starts -> rays, left on the stack (called inside [ ])
/frame_line_starts {
  usereg !d !N !h !lo
  [ :d getX cvi :d getY cvi :d getZ cvi ] !dv
  [ :N getX cvi :N getY cvi :N getZ cvi ] !Nv
  % the entry face's index along each axis, or -1 where d does not move along it
  [ 0 1 2 { !a :dv :a get dup 0 gt { pop 0 } { 0 lt { :Nv :a get } { -1 } ifelse } ifelse } for ] !face
  0 1 2 { !a
    :face :a get 0 ge {
      :a 1 add 3 mod !b  :a 2 add 3 mod !c
      0 1 :Nv :b get { !ib 0 1 :Nv :c get { !ic
        [ 0 0 0 ] dup :a :face :a get put dup :b :ib put dup :c :ic put !n
        true 0 1 :a 1 sub { !e :face :e get 0 ge { :n :e get :face :e get ne and } if } for
        { :n aload pop lattice_node { :lo :n aload pop vector3 :h mul add  :d :h mul ray } if } if
      } for } for
    } if
  } for
} def

% The octet script's whole job, driven by the parameters in the current dictionary.
/frame_run {
  usereg
  realtime !t0
  % --- the parameters, checked before anything is loaded or written: a bad one is refused with
  % exit status 2 and one line naming it, the value given, what it accepts and its default
  % (`default` has refused a -D of the wrong type already, e.g. -D cell=8mm)
  args length 1 gt {
    "frame_run frames one artefact, and was given " args length 0 fixed concat ":" concat
    args { " " exch concat concat } forall "; run it once for each" concat refuse
  } if
  cell 0 gt /cell "cell must be a positive number of mm" frame_param
  cells 0 ge /cells "cells must be 0 (use cell) or a positive number of cells along the longest side" frame_param
  radius 0 gt /radius "radius must be a positive number of mm" frame_param
  sides type /integertype eq { sides 3 ge sides 64 le and } { false } ifelse /sides "sides must be a whole number from 3 to 64" frame_param
  [ "solidify" "prism" ] false exch { joints eq or } forall /joints "joints must be solidify or prism" frame_param
  clearance 0 ge /clearance "clearance must be 0 or more mm" frame_param
  margin 0 ge /margin "margin must be 0 or more mm" frame_param
  [ "x" "y" "z" "auto" ] false exch { split_axis eq or } forall /split_axis "split_axis must be x, y, z or auto" frame_param
  split_at "auto" eq { true } { split_at 0 ge split_at 1 le and } ifelse /split_at "split_at must be a fraction from 0 to 1, or auto" frame_param
  [ "mm" "cm" "m" "in" ] false exch { units eq or } forall /units "units must be mm, cm, m or in" frame_param
  size 0 ge /size "size must be 0 (keep the scan's size) or a positive number of mm" frame_param
  density 0 gt /density "density must be a positive number of g/cm3" frame_param
  price 0 ge /price "price must be 0 or more (per gram)" frame_param
  pack_check
  % --- the artefact, in millimetres
  artefact null eq {
    /amphora_as_library true def "../examples/amphora.gml" run amphora "amphora" "(built-in amphora)"
  } {
    % the outputs' stem: the artefact's, or the distinct one a batch run was given (gmlrun a/x.obj b/x.obj)
    artefact loadmesh /artefact_stem where { pop artefact_stem } { null } ifelse dup null eq { pop artefact pathstem } if artefact
  } ifelse !path !stem
  units scaleunits !mesh
  size 0 gt {
    :mesh bbox exch sub dup getX exch dup getY exch getZ max max !longest
    :mesh size :longest div scale !mesh
  } if
  :mesh pack_turn !orient !mesh
  realtime !t_load
  % The artefact as a solid: every hole capped (scripts/lib/frame.gml's rule, see closeholes).
  % Carving, erosion, demoulding and the clearance measure all use it.
  :mesh closeholes !holes !solid
  % A mesh of degenerate triangles, or one flat as a sheet, has nothing to hold: refused here
  % with the reason (it would otherwise be framed, or get the wrong-units warning).
  :mesh bbox exch sub !ext0
  :ext0 getX :ext0 getY min :ext0 getZ min !thin  :ext0 getX :ext0 getY max :ext0 getZ max !wide
  :holes /surface_area_mm2 get :wide dup mul 1e-12 mul gt
    :path ": its " concat :mesh length 0 fixed concat " triangles have no area (each is a line or a point): no surface to frame" concat frame_need
  :thin :wide 1e-6 mul gt
    :path ": the artefact is flat, " concat :thin 3 fixed concat " mm thick and " concat :wide 1 fixed concat
    " mm across: a sheet of triangles, not a solid to frame" concat frame_need
  :holes /ambiguous get {
    "the scan is open: caps over " :holes /cap_area_mm2 get :holes /surface_area_mm2 get div 100 mul 0 fixed concat
    "% of its surface decide what counts as inside the artefact; check the cavity in the _frame.glb" concat warn
  } if
  :solid meshscene pop realtime !t_bvh
  :mesh bbox !amax !amin
  :amax :amin sub !asize
  :asize getX :asize getY max :asize getZ max !across
  :across 5 lt :across 3000 gt or {
    "the artefact is " :across 1 fixed concat " mm across, which looks like the wrong units; set -D units=mm, cm, m or in" concat warn
  } if
  % --- the box: artefact plus margin, grown to whole cells
  :amin margin sub !lo0  :amax margin add !hi0
  :hi0 :lo0 sub !bsize
  cells 0 gt { :bsize getX :bsize getY max :bsize getZ max cells div } { cell } ifelse !c
  :c 0 gt "cell must be positive (-D cell=...)" frame_need
  :bsize getX :c div 1e-9 sub ceiling
  :bsize getY :c div 1e-9 sub ceiling
  :bsize getZ :c div 1e-9 sub ceiling vector3 !ncell
  :lo0 :hi0 add 0.5 mul !centre
  :centre :ncell :c mul 0.5 mul sub !lo
  :centre :ncell :c mul 0.5 mul add !hi
  :c lattice_step mul !h
  :ncell lattice_step div !N
  % --- refused before any work when the lattice would be too big: one ray per lattice line,
  % at most (nodes on the three entry faces) per direction; each side's count is capped at 1e9
  % first, so that an absurd cell (-D cell=1e-300) gives this refusal and no overflow
  :N getX 1e9 min :N getY 1e9 min :N getZ 1e9 min vector3 !Nc
  :Nc getX 1 add :Nc getY 1 add mul :Nc getY 1 add :Nc getZ 1 add mul add :Nc getX 1 add :Nc getZ 1 add mul add
    lattice_dirs length mul !projected
  :projected maxstruts le
    "the lattice would have " :projected 0 fixed concat " struts, over the limit of " concat maxstruts 0 fixed concat
    " (counting one per lattice line, at most); use a larger cell (-D cell=..., -D cells=...) or raise --max-struts" concat frame_need
  % --- 1 rays from the box faces, 2 clipped to the box
  [ lattice_dirs { :lo :h :N 4 -1 roll frame_line_starts } forall ] !rays
  realtime !t_rays
  :rays :lo :hi clip !lines realtime !t_clip
  % --- 3 carved by the artefact (first to last hit along each line, on the capped solid)
  :lines :solid carve !carved realtime !t_carve
  "erode" 0.01 progress
  % --- 4 eroded for clearance: no point of a centre line nearer than radius + clearance
  radius clearance add !d
  :carved :solid :d erode !kept realtime !t_erode
  "split" 0.03 progress
  % --- 5 split by a plane, then demoulded: the base loses what would stop the artefact lifting
  % out along +n, the summit what would stop it lifting off along +n. The plane is split_axis at
  % split_at (a fraction of the artefact's extent), or chosen for the most support near the
  % artefact: strut length within reach = radius + clearance + cell/2 of its surface.
  :d :c 0.5 mul add !reach
  split_axis "auto" eq { [ 0 1 2 ] } { [ << /x 0 /y 1 /z 2 >> split_axis cvn get ] } ifelse !axes
  split_at "auto" eq { 0.5 } { split_at } ifelse !at0
  % the planes to build in full: the reference plane (at0) on each allowed axis, and with
  % split_at=auto the four best by the quick estimate
  [ :axes { !ax [ :ax :at0 ] } forall
    split_at "auto" eq {
      0 :kept :solid :d :reach partingplanes {
        !cand << /x 0 /y 1 /z 2 >> :cand /axis get cvn get !ax
        :axes false exch { :ax eq or } forall 1 index 4 lt and :cand /at get :at0 ne and { 1 add [ :ax :cand /at get ] exch } if
      } forall pop
    } if
  ] !tries
  null !best
  [ :tries { aload pop !at !ax
      [ (1,0,0) (0,1,0) (0,0,1) ] :ax get !n1
      :amin :asize :n1 mul :at mul :n1 mul add !p1
      :kept :solid :p1 :n1 :d :lo :hi frame_halves !info1 !above1 !below1
      :below1 length 0 gt :above1 length 0 gt and {
        :below1 :above1 joinlines :solid :reach support } { -1 } ifelse !sup1
      << /axis [ "x" "y" "z" ] :ax get /at :at /support_mm :sup1 /point :p1 /normal :n1 >> !try
      :best null eq { true } { :sup1 :best /support_mm get gt } ifelse {
        :try !best :below1 !below :above1 !above :info1 !hinfo
      } if
      :try
  } forall ] !tried
  :best /support_mm get 0 ge
    "the parting plane leaves a half with no struts connected to the frame; move it (-D split_at=..., -D split_axis=...)" frame_need
  :best /point get !p  :best /normal get !n
  :tried 0 get /support_mm get !midsup
  % loose pieces are removed inside frame_halves, so their time is in split's (loose reads 0)
  realtime dup !t_split !t_loose
  :below :above :solid :p :n :lo :hi :h :c pack_pads !pininfo !above !below
  :below :above :mesh :solid :p :n :lo :hi :h :c :reach pack_support !coverage !above !below
  :below :lo :hi :h :p :n true pack_label !blabel !below  :above :lo :hi :h :p :n false pack_label !alabel !above
  :below :solid :lo :hi :h :c :p :n true pack_bedcuts !bcuts !below  :above :solid :lo :hi :h :c :p :n false pack_bedcuts !acuts !above
  "struts" 0.09 progress
  % --- 6 struts: joined into one solid per half (joints=solidify), or the paper's prisms
  joints "solidify" eq {
    :below :p :n :n :solid :lo :hi :c frame_solid !bcert !bstats !base !below
    :above :p :n :n neg :solid :lo :hi :c frame_solid !acert !astats !summit !above
  } {
    % each prism cut at the plane on its own (clipmesh caps each shell apart)
    :below radius sides prism :p :n plane clipmesh !bclip !base
    :above radius sides prism :p :n neg plane clipmesh !aclip !summit
    << /clip :bclip >> !bstats << /clip :aclip >> !astats
    :base :solid clearance clearanceof !bcert  :summit :solid clearance clearanceof !acert
  } ifelse
  /pack_prepin << /base :base /summit :summit >> def
  :base :summit :p :n :pininfo pack_pins !pininfo !summit !base
  :pininfo /count get 0 gt { :base :solid clearance clearanceof !bcert  :summit :solid clearance clearanceof !acert } if
  :base :bcuts :c pack_bedpieces !bedb  :summit :acuts :c pack_bedpieces !beda
  realtime !t_struts
  "measure" 0.22 progress
  % --- the fit, measured on what is written: the distance from each solid to the artefact
  % (clearanceof's measured minimum, beside its certified bound), and whether the artefact's
  % vertices can move out along the pull directions without meeting a strut
  :bcert /measured_mm get !bclear  :acert /measured_mm get !aclear
  :bclear :aclear min !clear
  :base :solid :n pullblocked !bblocked
  :summit :solid :n neg pullblocked !ablocked
  :hinfo /bpieces get !bpieces :hinfo /bstruts get !bstruts :hinfo /apieces get !apieces :hinfo /astruts get !astruts
  realtime !t_measure
  "write" 0.25 progress
  % --- 7 files and the report
  outdir "/" concat :stem concat !prefix
  [ [ "base" :base :below :bstats :bpieces :bstruts :bclear :bblocked :n :hinfo /base_demould get ]
    [ "summit" :summit :above :astats :apieces :astruts :aclear :ablocked :n neg :hinfo /summit_demould get ] ] !halves
  [ :halves { aload pop !dm !pull !blocked !hclear !lstruts !lpieces !stats !segs !m !name
      :prefix "_" concat :name concat ".stl" concat !file
      "write " :name concat :name "base" eq { 0.25 } { 0.27 } ifelse progress
      realtime !t_ws :m :file savemesh realtime !t_w0
      joints "solidify" eq {
        :m volume !vol
        << /volume_method "exact: the signed volume of the closed, manifold mesh written" >> !vinfo
      } {
        :segs radius sides :p :pull plane unionvolumeat !uv  :uv /volume get !vol
        << /volume_method "union of the overlapping prisms cut at the plane: exact cut prism volumes minus their overlap, integrated by parallel rays"
           /volume_error_mm3 :uv /error get /ray_spacing_mm :uv /spacing get >> !vinfo
      } ifelse
      realtime !t_w1
      :name :m pack_unpinned :p :pull plane pastplane !past
      :m bbox exch sub dup getX exch dup getY exch getZ mul mul !boxvol
      :vol density mul 1000 div !mass
      << /name :name /file :file /triangles :m length /volume_mm3 :vol
         /fill_fraction :vol :boxvol div /mass_g :mass /cost :mass price mul /struts :segs length
         /loose_pieces_removed :lpieces /loose_struts_removed :lstruts
         /nodes :stats /nodes known { :stats /nodes get } { 0 } ifelse
         /fallback_nodes :stats /fallback_nodes known { :stats /fallback_nodes get } { 0 } ifelse
         /solid :stats
         /min_clearance_mm :hclear
         /past_plane_mm :past /distance_mm get /past_plane_mm3 :past /volume_mm3 get
         /removable :blocked 0 eq /blocked_vertices :blocked /artefact_moves :pull
         /demould << /struts_trimmed :dm /trimmed get /struts_removed :dm /removed get /length_removed_mm :dm /length_removed_mm get >>
         /timings_ms << /write :t_w0 :t_ws sub /volume :t_w1 :t_w0 sub >> >>
      dup :vinfo { put dup } forall pop
  } forall ] !parts
  :parts { !q :q frame_pieces 1 gt {
      "the " :q /name get concat " comes out as " concat :q frame_pieces 0 fixed concat
      " separate pieces, not one part: print them apart, or change the cell, radius or split (see parts/solid/pieces in the report)" concat warn
  } if } forall
  :prefix "base" :bedb pack_write_pieces :prefix "summit" :beda pack_write_pieces concat !pieceinfo
  "write glb" 0.29 progress
  % the artefact coloured by how far it lies from the nearest strut (pack_bands)
  [ [ "base" :base (0.85,0.55,0.2) ] [ "summit" :summit (0.2,0.5,0.85) ] :below :above :mesh :solid :reach :c pack_bands ]
    :prefix "_frame.glb" concat savescene
  "write 3mf" 0.30 progress
  % for a print service: both halves as named, coloured objects in millimetres
  [ [ "base" :base (0.85,0.55,0.2) ] [ "summit" :summit (0.2,0.5,0.85) ] ] :prefix "_frame.3mf" concat savescene
  "preview" 0.78 progress
  % the preview: the summit lifted off along its pull direction +n by 0.6 of the box's height
  % along n, seen with n up, so the cavity, the artefact in it and both halves show apart
  [ [ "base" :base (0.85,0.55,0.2) ] [ "summit" :summit :n :hi :lo sub :n dot abs 0.6 mul mul translate (0.2,0.5,0.85) ]
    [ "artefact" :mesh (0.9,0.9,0.85) ] :n :hi :lo sub :n dot abs 0.6 mul mul :blabel :alabel pack_label_parts ]
    << /up :n >> [ 800 600 ] :prefix "_preview.png" concat render
  :blabel :base :n :prefix pack_label_closeup
  << /artefact << /path :path /triangles :mesh length /bbox_mm [ :amin :amax ] >>
     /parameters frame_parameters
     /orientation :orient /pins :pininfo /label << /base :blabel /summit :alabel >> /coverage :coverage
     /bed << /size_mm bed "" eq { null } { bed bedsize } ifelse /cuts << /base :bcuts /summit :acuts >> /pieces :pieceinfo >>
     /parts :parts
     /struts :below length :above length add
     /min_clearance_mm :clear
     /halves_overlap_mm3 0 :parts { /past_plane_mm3 get add } forall
     /clearance_guaranteed :bcert /certified get :acert /certified get and
     /clearance_lower_bound_mm :bcert /lower_bound_mm get :acert /lower_bound_mm get min
     /erosion_mm :d
     /split << /point :p /normal :n /axis :best /axis get /at :best /at get /chosen split_at "auto" eq split_axis "auto" eq or >>
     /support << /rule "strut centre line within reach_mm of the artefact, after demoulding and loose-piece removal"
                 /reach_mm :reach /support_mm :best /support_mm get /reference_plane_mm :midsup
                 /reference_plane << /axis :tried 0 get /axis get /at :at0 >> /planes_built :tried length
                 /tried :tried >>
     /solid << /hole_loops :holes /loops get /cap_area_mm2 :holes /cap_area_mm2 get /surface_area_mm2 :holes /surface_area_mm2 get
               /ambiguous :holes /ambiguous get /cracks_left :holes /cracks get >>
     /cells_per_axis :ncell  /cell_mm :c
     /seconds realtime :t0 sub 1000 div
     /timings_ms << /load :t_load :t0 sub /bvh :t_bvh :t_load sub /rays :t_rays :t_bvh sub /clip :t_clip :t_rays sub
                    /carve :t_carve :t_clip sub /erode :t_erode :t_carve sub /split :t_split :t_erode sub
                    /loose :t_loose :t_split sub /struts :t_struts :t_loose sub /measure :t_measure :t_struts sub /write_volume_clearance realtime :t_struts sub >>
  >> dup !report :prefix "_report.json" concat writejson
  % --- the same for people: one self-contained HTML page (tables, the distance histograms, a 3D
  % view in which the summit lifts off along n)
  << /title "gmlrun frame for " :stem concat
     /report :report
     /scene [ [ "base" :below (0.85,0.55,0.2) ] [ "summit" :above (0.2,0.5,0.85) ] [ "artefact" :mesh (0.9,0.9,0.85) ] ]
     /lift [ "summit" ] /pull :n /radius radius
     /images [ [ "the summit lifted off the base" :prefix "_preview.png" concat ] ]
     /histograms [ [ [ "base" :base ] [ "summit" :summit ] ] { aload pop !hm !hn
         :hm :solid 40 :c distancehist dup /marker clearance put
         dup /caption "the " :hn concat ": distance from its vertices to the artefact (the dashed line is the clearance set)" concat put
     } forall ]
  >> :prefix "_report.html" concat htmlreport
  "done" 1 progress
  % --- the table
  "frame for " print :path print "  (" print :stem print ")\n" print
  "  part    segments   struts   triangles   volume mm3   fill %   mass g    cost   pieces\n" print
  :parts { !q
    "  " print :q /name get print :q /name get length 8 exch sub { " " print } repeat
    :q /struts get 0 fixed 8 frame_pad print
    :q /solid get /struts known { :q /solid get /struts get 0 fixed } { "-" } ifelse 9 frame_pad print
    :q /triangles get 0 fixed 12 frame_pad print
    :q /volume_mm3 get 0 fixed 13 frame_pad print
    :q /fill_fraction get 100 mul 2 fixed 9 frame_pad print
    :q /mass_g get 2 fixed 9 frame_pad print
    :q /cost get 2 fixed 8 frame_pad print
    :q frame_pieces dup 1 gt { 0 fixed " (!)" concat } { 0 fixed } ifelse 9 frame_pad print "\n" print
  } forall
  "  segments: lattice lines as cut by carving, erosion and the split; struts: node-to-node pieces in the solid\n" print
  :report /halves_overlap_mm3 get 0 gt {
    "  HALVES OVERLAP up to " print :report /halves_overlap_mm3 get 1 fixed print " mm3 past the plane: base reaches " print
    :parts 0 get /past_plane_mm get 3 fixed print " mm past it, summit " print :parts 1 get /past_plane_mm get 3 fixed print " mm\n" print
  } if
  :orient :pininfo pack_table
  "  min clearance " print :clear 3 fixed print " mm (" print :report /clearance_guaranteed get { "guaranteed >= " clearance 3 fixed concat } { "NOT guaranteed" } ifelse print
  "); removable: base " print :bblocked 0 eq { "yes" } { "NO" } ifelse print
  ", summit " print :ablocked 0 eq { "yes" } { "NO" } ifelse print
  "\n  split " print :best /axis get print " at " print :best /at get 2 fixed print
  ", support " print :best /support_mm get 0 fixed print " mm; " print
  :report /seconds get 2 fixed print " s; wrote " print :prefix print "_{base,summit}.stl, _frame.glb, _frame.3mf, _preview.png, _report.json, _report.html\n" print
} def

% bool message frame_need: refuses the run (exit status 2) with message unless bool is true.
/frame_need { exch { pop } { refuse } ifelse } def
% bool /name message frame_param: refuses parameter name unless bool is true, in one line:
% "-D cell=0: cell must be a positive number of mm (default 10)" (refuseparam).
/frame_param { 3 -1 roll { pop pop } { refuseparam } ifelse } def

% segs p n out solid lo hi cell frame_solid -> segs mesh stats cert: the struts joined into one
% solid, ends on the plane (p, n) flat, then cut at it (clipmesh keeps the side opposite out,
% the normal towards the other half: struts lying in the plane keep their half on this side, and
% nothing reaches past the plane), with the clearance certified on the solid itself (clearanceof:
% every surface triangle clears the artefact by the distance's Lipschitz bound, refined where
% needed). The sleeves and caps
% are within radius of centre lines that keep radius + clearance; only node hulls can bulge
% nearer. Where a triangle cannot be certified, the node hulls holding those points (each
% lies in a ball B(c, R) that solidifyat reports) are cut out - their struts end apart,
% capped - and the half is rebuilt, at most four times.
/frame_solid {
  usereg !c !hi !lo !solid !out !n !p !segs
  0 !cut 0 !rounds 0 !lpieces 0 !lstruts
  {
    :segs radius sides :p :n plane solidifyat !stats !m
    :m :p :out plane clipmesh !clip !m
    :rounds 1 add !rounds
    % A node hull wider than a cell means solidify merged a chain of nodes across struts too
    % short for their rings (fat struts in small cells): the solid would be a blob.
    :stats /node_bounds get maxradius !rmax
    :rmax :c le
      "the struts are too thick for the cell: solidify merged nodes into one hull of radius " :rmax 1 fixed concat
      " mm; use a larger cell or a smaller radius (-D cell=..., -D radius=...), or -D joints=prism" concat frame_need
    :m :solid clearance clearanceof !cert
    :cert /certified get :rounds 4 ge or { exit } if
    :stats /node_bounds get :cert /failing get ballsholding !bad
    :bad length 0 eq { exit } if
    :cut :bad length add !cut
    :segs :bad radius 1.5 mul cutballs :lo :hi keepconnected :lstruts add !lstruts :lpieces add !lpieces !segs
  } loop
  :stats /detached_struts known { :stats /detached_struts get 0 gt {
    :stats /detached_struts get 0 fixed " struts were too short for their node hulls and are separate, overlapping prisms: the half is not one solid part; use a larger cell or a smaller radius (-D cell=..., -D radius=...)" concat warn
  } if } if
  :stats dup /node_bounds undef
  dup /nodes_cut_for_clearance :cut put  dup /solidify_rounds :rounds put
  dup /clip :clip put
  dup /clearance_guaranteed :cert /certified get put
  dup /clearance_lower_bound_mm :cert /lower_bound_mm get put
  dup /loose_pieces_after_cuts :lpieces put  dup /loose_struts_after_cuts :lstruts put pop
  :segs :m :stats :cert
} def

% kept solid p n d lo hi frame_halves -> below above info: the eroded lines split by the plane
% (p, n), each half demoulded (base: nothing of the solid below along -n within d; summit:
% nothing above along +n) and rid of pieces that no longer reach the box [lo, hi].
/frame_halves {
  usereg !hi !lo !d !n !p !solid !kept
  :kept :p :n plane split !above !below
  :below :solid :n neg :d demould !bdm !below
  :above :solid :n :d demould !adm !above
  :below :lo :hi keepconnected !bstruts !bpieces !below
  :above :lo :hi keepconnected !astruts !apieces !above
  :below :above
  << /base_demould :bdm /summit_demould :adm /bpieces :bpieces /bstruts :bstruts /apieces :apieces /astruts :astruts >>
} def

% part frame_pieces -> n: the closed shells in a part's solid (1 when joints=prism: no count)
/frame_pieces { /solid get dup /pieces known { /pieces get } { pop 1 } ifelse } def

% string width frame_pad -> string padded on the left to width
/frame_pad {
  usereg !w !s
  :w :s length sub dup 0 gt { string 0 1 2 index length 1 sub { 1 index exch 32 put } for :s concat } { pop :s } ifelse
} def
