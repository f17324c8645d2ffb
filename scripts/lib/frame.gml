% frame.gml: the shared frame-building library (Sa et al., VAST 2012). A lattice script says what
% its lattice is and calls frame_run, which builds the frame in stages over one frame dictionary:
%   frame_check   the parameters (a bad one refused, exit status 2, before anything is read)
%   frame_load    the artefact in mm, capped into a solid, refused when it has nothing to hold
%   frame_box     the box: artefact plus margin, grown to whole cells
%   frame_lattice the lattice: a lines value (strut segments, a radius at each end), clipped
%   frame_carve   carved by the artefact, radii by the field, eroded for clearance
%   frame_split   split by the parting plane and demoulded, loose pieces removed
%   frame_struts  struts joined into one solid per half (or the paper's prisms)
%   frame_measure clearance, removability, the contact radius and the uniform lattice's mass
%   frame_write   STEM_{base,summit}.stl, _frame.glb, _frame.3mf, _preview.png, _report.json/html
%   frame_table   the table on stdout
% Each stage is `frame STAGE`: it reads what the stages before put in the dictionary and puts
% its own results there. A script may call them one by one, redefine one before frame_run, or
% look at `frame` (the last run's dictionary) at the REPL. frame_stages lists them in order.
%
% The lattice, from one of these (the first defined wins):
%   lattice_make  a procedure frame -> lines: any GML that makes segments (frame has /lo /hi
%                 /cell /ncell, the box and its cells; /solid, the artefact)
%   lattice_cell  a lines value of struts in cell coordinates ([0,1]^3), tiled over the box
%   lattice_dirs, lattice_node, lattice_step: the paper's rays from the box faces, one per lattice
%                 line: integer strut directions, a procedure i j k -> bool (is it a node?) and
%                 the node grid's step as a fraction of the cell. Whole lines are carved by the
%                 paper's rule (first to last hit, carve); any other lattice segment by segment
%                 (carvesegs). lattice_carve, a procedure lines solid -> lines, overrides it.
% and optionally lattice_field, a procedure point distance -> radius: the radius at each strut
% end, from the point and its distance to the artefact; without it every strut has `radius`.

% --- the parameters, declared here once with default so that -D sets them. A script that wants
% another default declares the parameter itself first (`/cell 14 default`).
/frame_defaults [
  /cell 10          % cell size, mm
  /cells 0          % cells along the longest axis; when > 0 it sets cell
  /radius 0.75      % strut radius, mm (with a field: its value where struts bear the artefact)
  /min_radius 0.2   % the thinnest strut radius that prints, mm: a thinner strut is refused
  /sides 8          % sides of each strut's polygon
  /joints "solidify"  % solidify: struts joined into one solid per half; prism: the paper's overlapping prisms
  /clearance 1      % gap between struts and artefact, mm
  /margin 5         % lattice around the artefact's bounding box, mm
  /split_axis "z"   % x, y or z: the normal of the parting plane
  /split_at 0.5     % where the plane cuts, as a fraction of the artefact's extent, or auto
  /units "mm"       % units of the artefact file: mm, cm, m or in
  /size 0           % when > 0, scale the artefact so that its longest side is this many mm
  /density 1.3      % g/cm3 of the printed material (the paper's)
  /price 0.166      % cost per gram (the paper's)
] def
0 2 frame_defaults length 1 sub { frame_defaults exch 2 getinterval aload pop 1 index where { pop pop pop } {
  1 index /split_at eq { [ "auto" ] defaultor } { default } ifelse } ifelse } for
/frame_parameters where { pop } { /frame_parameters << 0 2 frame_defaults length 1 sub { frame_defaults exch get dup load } for >> def } ifelse

"shapes.gml" run
"pack.gml" run

/frame_stages [ /frame_check /frame_load /frame_box /frame_lattice /frame_carve /frame_split /frame_pack
  /frame_struts /frame_pins /frame_measure /frame_write /frame_table ] def

% frame_run: every stage in turn over a new frame dictionary, left in `frame`.
/frame_run {
  << /t0 realtime /parameters frame_parameters >> dup /frame exch def
  frame_stages { 1 index exch load exec } forall pop
} def

% frame frame_check: refuses a bad parameter with exit status 2 and one line naming it, the
% value given, what it accepts and its default (`default` has refused a -D of the wrong type
% already, e.g. -D cell=8mm).
/frame_check {
  pop
  args length 1 gt {
    "frame_run frames one artefact, and was given " args length 0 fixed concat ":" concat
    args { " " exch concat concat } forall "; run it once for each" concat refuse
  } if
  cell 0 gt /cell "cell must be a positive number of mm" frame_param
  cells 0 ge /cells "cells must be 0 (use cell) or a positive number of cells along the longest side" frame_param
  radius 0 gt /radius "radius must be a positive number of mm" frame_param
  radius min_radius ge /radius "radius must be at least min_radius, the thinnest strut that prints (-D min_radius=..., default 0.2 mm)" frame_param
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
} def

% frame frame_load: /mesh /stem /path (the artefact in mm), /solid (holes capped: carving,
% erosion, demoulding and the clearance measure use it), /holes, /amin /amax /asize.
/frame_load {
  usereg !F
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
  :F << /path :path /stem :stem /mesh :mesh /solid :solid /holes :holes /amin :amin /amax :amax /asize :asize
        /orient :orient /t_load :t_load /t_bvh :t_bvh >> { put :F } forall pop
} def

% frame frame_box: /lo /hi (the artefact plus margin, grown to whole cells about its centre),
% /cell (mm) and /ncell (cells along each axis).
/frame_box {
  usereg !F
  :F /amin get margin sub !lo0  :F /amax get margin add !hi0
  :hi0 :lo0 sub !bsize
  cells 0 gt { :bsize getX :bsize getY max :bsize getZ max cells div } { cell } ifelse !c
  :c 0 gt "cell must be positive (-D cell=...)" frame_need
  % 1e-9 below: a side that is a whole number of cells up to rounding (3.0000000000000004) gets no extra cell
  :bsize getX :c div 1e-9 sub ceiling
  :bsize getY :c div 1e-9 sub ceiling
  :bsize getZ :c div 1e-9 sub ceiling vector3 !ncell
  :lo0 :hi0 add 0.5 mul !centre
  :F /lo :centre :ncell :c mul 0.5 mul sub put
  :F /hi :centre :ncell :c mul 0.5 mul add put
  :F /cell :c put  :F /ncell :ncell put
} def

% frame frame_lattice: /lines, the lattice clipped to the box, each end with its radius (the
% field's, later, or radius), and /carve, the rule that carves it.
/frame_lattice {
  usereg !F
  /lattice_make where { pop :F lattice_make
      dup type /linestype eq "lattice_make must leave a lines value (struts: [ [p q] ... ] lines)" frame_need { carvesegs } } {
    /lattice_cell where { pop lattice_cell
      dup type /linestype eq "lattice_cell must be a lines value (struts in cell coordinates: [ [p q] ... ] lines)" frame_need
      :F /lo get :F /ncell get :F /cell get tile { carvesegs } } {
      :F frame_rays { carve } } ifelse } ifelse !rule !L
  /lattice_carve where { pop /lattice_carve load !rule } if
  { frame_keepone } !keep
  realtime !t_rays
  :F /own_radii :L type /linestype eq { :L maxradius 0 gt } { false } ifelse put
  :L :F /lo get :F /hi get clip radius fillradius !lines realtime !t_clip
  :F /lines :lines put  :F /carve ;rule put  :F /keep ;keep put
  :F /t_rays :t_rays put  :F /t_clip :t_clip put
} def

% frame frame_rays -> rays: the paper's lattice, one ray per lattice line from the box faces
% (lattice_dirs, lattice_node, lattice_step), refused before any work when it would be too big:
% at most (nodes on the three entry faces) per direction, each side's count capped at 1e9 first
% so that an absurd cell (-D cell=1e-300) gives this refusal and no overflow.
/frame_rays {
  usereg !F
  :F /lo get !lo
  :F /cell get lattice_step mul !h
  :F /ncell get lattice_step div !N
  :N getX 1e9 min :N getY 1e9 min :N getZ 1e9 min vector3 !Nc
  :Nc getX 1 add :Nc getY 1 add mul :Nc getY 1 add :Nc getZ 1 add mul add :Nc getX 1 add :Nc getZ 1 add mul add
    lattice_dirs length mul !projected
  :projected maxstruts le
    "the lattice would have " :projected 0 fixed concat " struts, over the limit of " concat maxstruts 0 fixed concat
    " (counting one per lattice line, at most); use a larger cell (-D cell=..., -D cells=...) or raise --max-struts" concat frame_need
  [ lattice_dirs { :lo :h :N 4 -1 roll frame_line_starts } forall ]
} def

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

% frame frame_carve: /kept, the lines carved by the artefact (the lattice's rule), given their
% radii by lattice_field, and eroded: no point of a centre line nearer the artefact than
% clearance plus its own radius. With a field, the radii are set again at the eroded ends and
% eroded once more, so the ends that bear the artefact have the field's radius there.
/frame_carve {
  usereg !F
  :F /solid get !solid
  :F /lines get :solid :F /carve get exec !carved realtime !t_carve
  "erode" 0.01 progress
  /lattice_field where { pop
    :carved :solid frame_field :solid clearance erodestruts :solid frame_field :solid clearance erodestruts
  } { :carved :solid clearance erodestruts } ifelse !kept realtime !t_erode
  :kept maxradius radius max !rmax
  :F << /kept :kept /rmax :rmax /d :rmax clearance add /t_carve :t_carve /t_erode :t_erode >> { put :F } forall pop
} def

% lines solid frame_field -> lines: each end's radius lattice_field of the point and its
% distance to the artefact (refused unless a positive number).
/frame_field {
  usereg !solid !L
  :L segments !segs
  :solid [ :segs { aload pop } forall ] distanceto !ds
  [ 0 1 :segs length 1 sub { !i
      :segs :i get aload pop !q !p
      [ :p :q :p :ds :i 2 mul get lattice_field :q :ds :i 2 mul 1 add get lattice_field ]
      dup 2 get frame_goodradius dup 3 get frame_goodradius
  } for ] lines
} def
/frame_goodradius {
  dup type dup /realtype eq exch /integertype eq or { 0 gt } { pop false } ifelse
  "lattice_field must give a positive radius (mm) at every strut end" frame_need
} def

% frame frame_split: the parting plane (/best: axis, at, point, normal), the halves' segments
% /below and /above, demoulded (the base loses what would stop the artefact lifting out along
% +n, the summit what would stop it lifting off along +n) and rid of loose pieces. The plane is
% split_axis at split_at (a fraction of the artefact's extent), or chosen for the most support
% near the artefact: strut length within reach = erosion distance + cell/2 of its surface; of
% several planes, the one with the most support whose feelers bring every place of the artefact
% within a cell of a strut goes first (/coverage_mm, the largest distance after them, on the
% planes looked at, the most support first, up to the first within a cell).
/frame_split {
  usereg !F
  "split" 0.03 progress
  :F /kept get !kept  :F /solid get !solid  :F /d get !d
  :F /amin get !amin  :F /asize get !asize  :F /lo get !lo  :F /hi get !hi
  :d :F /cell get 0.5 mul add !reach
  :F /cell get !c  /lattice_step where { pop :c lattice_step mul } { :c } ifelse !h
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
      :kept :solid :p1 :n1 :d :lo :hi :F /keep get frame_halves !info1 !above1 !below1
      :below1 length 0 gt :above1 length 0 gt and {
        :below1 :above1 joinlines :solid :reach support } { -1 } ifelse !sup1
      << /axis [ "x" "y" "z" ] :ax get /at :at /support_mm :sup1 /point :p1 /normal :n1 >> !try
      :best null eq { true } { :sup1 :best /support_mm get gt } ifelse {
        :try !best :below1 !below :above1 !above :info1 !hinfo
      } if
      [ :try :below1 :above1 :info1 ]
  } forall ] !built
  [ :built { 0 get } forall ] !tried
  % with several planes, their coverage after feelers (pack_support, without the pins' pads),
  % the most support first: the first that brings every place within a cell is taken, else the
  % one with the most support
  :tries length 1 gt {
    [ :built { dup 0 get /support_mm get 0 ge { } { pop } ifelse } forall ] !left
    { :left length 0 eq { exit } if
      0 !m
      0 1 :left length 1 sub { !k :left :k get 0 get /support_mm get :left :m get 0 get /support_mm get gt { :k !m } if } for
      :left :m get aload pop !info1 !above1 !below1 !try
      [ 0 1 :left length 1 sub { !k :k :m ne { :left :k get } if } for ] !left
      :below1 :above1 :F /mesh get :solid :try /point get :try /normal get :lo :hi :h :c :reach null pack_support !cov1 pop pop
      :try /coverage_mm :cov1 /after get /both get /max_mm get put
      :try /coverage_mm get :c le { :try !best :below1 !below :above1 !above :info1 !hinfo exit } if
    } loop
  } if
  :best /support_mm get 0 ge
    "the parting plane leaves a half with no struts connected to the frame; move it (-D split_at=..., -D split_axis=...)" frame_need
  % loose pieces are removed inside frame_halves, so their time is in split's (loose reads 0)
  realtime !t_split
  :F << /best :best /tried :tried /reach :reach /below :below /above :above /hinfo :hinfo
        /p :best /point get /n :best /normal get /t_split :t_split /t_loose :t_split >> { put :F } forall pop
} def

% frame frame_pack: what packaging adds to the halves' segments (scripts/lib/pack.gml): the
% pads that will carry the pins (/pininfo), feelers towards unsupported parts of the artefact
% (/coverage), the label's strokes (/blabel /alabel) and the cuts that fit a half to the bed
% (/bcuts /acuts). h is the node grid's step (the cell, for lattices without lattice_step).
% Then frame_refit may choose the plane again; the warnings said are the kept frame's only.
/frame_pack {
  usereg !F
  { :F frame_packhalves } frame_quiet :F exch frame_refit { warn } forall
} def
% proc frame_quiet -> [message ...]: runs proc with the warnings it gives held, not said
/frame_quiet {
  << /warn { [ exch ] frame_warned exch concat /frame_warned exch def } /frame_warned [ ] >> begin exec frame_warned end
} def
/frame_packhalves {
  usereg !F
  :F /below get !below  :F /above get !above  :F /solid get !solid  :F /p get !p  :F /n get !n
  :F /lo get !lo  :F /hi get !hi  :F /cell get !c  :F /reach get !reach
  /lattice_step where { pop :c lattice_step mul } { :c } ifelse !h
  :below :above :solid :p :n :lo :hi :h :c pack_pads !pininfo !above !below
  :below :above :F /mesh get :solid :p :n :lo :hi :h :c :reach :pininfo pack_support !coverage !above !below
  :coverage /across_lines get aload pop !aacross !bacross  :coverage /across_lines undef
  :below :lo :hi :h :p :n true pack_label !blabel !below  :above :lo :hi :h :p :n false pack_label !alabel !above
  :below :solid :lo :hi :h :c :p :n true pack_bedcuts !bcuts !below  :above :solid :lo :hi :h :c :p :n false pack_bedcuts !acuts !above
  :F << /below :below /above :above /pininfo :pininfo /coverage :coverage /bacross :bacross /aacross :aacross /blabel :blabel /alabel :alabel
        /bcuts :bcuts /acuts :acuts >> { put :F } forall pop
} def

% frame frame_refit: when the default plane (split_axis and split_at not given) leaves places of
% the artefact farther than a cell from every strut after the feelers, and some of them for a
% reason another plane can change (enclosed: no place within a cell lets either half off; across:
% only from the other side of the plane), the plane is chosen again as -D split_axis=auto
% -D split_at=auto would (frame_split, then frame_packhalves), and the better of the two frames
% kept: the smaller largest distance after feelers (the default plane on a tie). stderr and the
% report's split/refit say so (frame w0 frame_refit -> warnings: w0, the first packing's held
% warnings, or the kept frame's, and the refit's line), and when the default plane is kept its
% coverage/why adds what the other planes left; /tried starts with the default plane, its
% coverage_mm the largest distance it left. Places left for other reasons (undercuts, no
% straight feeler: the mug at 4 mm cells) keep the default plane at no cost.
/frame_refit {
  usereg !w0 !F
  :F /coverage get !cov0  :cov0 /after get /both get /max_mm get !m0  :F /best get !b0
  :m0 :F /cell get gt /split_axis given not and /split_at given not and :cov0 /enclosed get :cov0 /across get add 0 gt and {
    realtime !t1
    :b0 /coverage_mm :m0 put
    [ /below /above /best /tried /reach /hinfo /p /n /t_split /t_loose /pininfo /coverage /bacross /aacross
      /blabel /alabel /bcuts /acuts ] !keys
    << :keys { dup :F exch get } forall >> !old
    { << /split_axis "auto" /split_at "auto" >> begin :F frame_split end :F frame_packhalves } frame_quiet !w1
    :F /coverage get /after get /both get /max_mm get !m1  :F /best get !b1
    :m1 :m0 lt !better
    :better {
      :F /tried [ :b0 :F /tried get { dup /axis get :b0 /axis get eq 1 index /at get :b0 /at get eq and { pop } if } forall ] put
      :w1 !w0
    } { :old { :F 3 1 roll put } forall } ifelse
    % the reasons' hints to try other planes: the frame has
    :F /coverage get dup /why get null eq { pop } {
      dup /why get :better {
        " This plane was chosen as -D split_axis=auto -D split_at=auto would: the default, " :b0 /axis get concat " at " concat
        :b0 /at get 2 fixed concat ", left " concat :m0 2 fixed concat " mm." concat
      } {
        " The frame tried the planes -D split_axis=auto -D split_at=auto would build: the best, " :b1 /axis get concat " at " concat
        :b1 /at get 2 fixed concat ", leaves " concat :m1 2 fixed concat " mm, so the default plane is kept." concat
      } ifelse concat /why exch put
    } ifelse
    << /rule "the default plane left places past a cell after feelers, enclosed or across: the plane chosen again as split_axis=auto split_at=auto, the smaller largest distance after feelers kept"
       /from << /axis :b0 /axis get /at :b0 /at get /max_mm :m0 /places_left :cov0 /places_left get /enclosed :cov0 /enclosed get
                /across :cov0 /across get >>
       /to << /axis :b1 /axis get /at :b1 /at get /max_mm :m1 /places_left :F /coverage get /places_left get >>
       /kept :better { "auto" } { "default" } ifelse /seconds realtime :t1 sub 1000 div >> !rf
    :F /coverage get dup /places_left get !n1 pop
    :better {
      "the " :b0 /axis get concat " plane at " concat :b0 /at get 2 fixed concat " left " concat :cov0 /places_left get 0 fixed concat
      " places farther than a cell from every strut (" concat :m0 2 fixed concat " mm); framed at " concat :b1 /axis get concat " "
      concat :b1 /at get 2 fixed concat " instead (" concat :m1 2 fixed concat " mm" concat
      :n1 0 gt { ", " :n1 0 fixed concat :n1 1 eq { " place left)" } { " places left)" } ifelse concat concat } { ", every place within a cell)" concat } ifelse
    } {
      "the " :b0 /axis get concat " plane at " concat :b0 /at get 2 fixed concat " leaves " concat :cov0 /places_left get 0 fixed concat
      " places farther than a cell from every strut (" concat :m0 2 fixed concat " mm), and no other plane does better (the best, "
      concat :b1 /axis get concat " " concat :b1 /at get 2 fixed concat ", leaves " concat :m1 2 fixed concat " mm): kept" concat
    } ifelse :w0 exch [ exch ] concat !w0
    :F /refit :rf put
  } if
  :w0
} def

% frame frame_struts: /base and /summit, the halves' meshes: the struts joined into one solid
% per half (joints=solidify) or the paper's prisms, each cut at the plane; /bstats /astats and
% the clearance certificates /bcert /acert.
/frame_struts {
  usereg !F
  "struts" 0.09 progress
  :F /p get !p  :F /n get !n  :F /solid get !solid
  joints "solidify" eq {
    :F /below get :p :n :n :solid :F /lo get :F /hi get :F /cell get :F /bacross get frame_solid !bcert !bstats !base !below
    :F /above get :p :n :n neg :solid :F /lo get :F /hi get :F /cell get :F /aacross get frame_solid !acert !astats !summit !above
  } {
    % each prism cut at the plane on its own (clipmesh caps each shell apart)
    :F /below get dup !below radius sides prism :p :n plane clipmesh !bclip !base
    :F /above get dup !above radius sides prism :p :n neg plane clipmesh !aclip !summit
    << /clip :bclip >> !bstats << /clip :aclip >> !astats
    :base :solid clearance clearanceof !bcert  :summit :solid clearance clearanceof !acert
  } ifelse
  realtime !t_struts
  :F << /below :below /above :above /base :base /summit :summit /bstats :bstats /astats :astats
        /bcert :bcert /acert :acert /t_struts :t_struts >> { put :F } forall pop
} def

% frame frame_pins: the pins built on the base's flat face and the sockets into the summit's
% (the halves before them kept in pack_prepin, for what lies past the plane), the clearance
% certified again when there are pins, and each half cut into pieces that fit the bed.
/frame_pins {
  usereg !F
  :F /base get !base  :F /summit get !summit  :F /solid get !solid  :F /cell get !c
  /pack_prepin << /base :base /summit :summit >> def
  :base :summit :F /p get :F /n get :F /pininfo get pack_pins !pininfo !summit !base
  :pininfo /count get 0 gt {
    :F /bcert :base :solid clearance clearanceof put  :F /acert :summit :solid clearance clearanceof put
  } if
  :F << /base :base /summit :summit /pininfo :pininfo
        /bedb :base :F /bcuts get :c pack_bedpieces /beda :summit :F /acuts get :c pack_bedpieces >> { put :F } forall pop
} def

% frame frame_measure: the fit, measured on what is written: the distance from each solid to the
% artefact (clearanceof's measured minimum, beside its certified bound), whether the artefact's
% vertices can move out along the pull directions without meeting a strut, the contact radius
% (the smallest strut radius at an end that bears the artefact) and, with a field, the mass of
% the same struts all at the contact radius.
/frame_measure {
  usereg !F
  "measure" 0.22 progress
  :F /solid get !solid  :F /n get !n
  :F /base get :solid :n pullblocked !bblocked
  :F /summit get :solid :n neg pullblocked !ablocked
  % every strut has radius unless the lattice or a field gave its own
  /lattice_field where { pop true } { :F /own_radii get } ifelse {
    :F /below get :F /above get joinlines !all
    :all segments !segs  :all radii !rr
    :solid [ :segs { aload pop } forall ] distanceto !ds
    null 0 1 :segs length 1 sub { !i 0 1 1 { !e
        :ds :i 2 mul :e add get :rr :i get :e get dup !r clearance add 0.05 add :F /cell get 0.02 mul add le {
          dup null eq { pop :r } { :r min } ifelse } if
    } for } for dup null eq { pop radius } if
  } { radius } ifelse !contact
  /lattice_field where { pop
    [ [ :F /below get :n ] [ :F /above get :n neg ] ] { aload pop !out !segs1
      :segs1 length 0 eq { 0 } {
        joints "solidify" eq { :segs1 :contact withradius radius sides :F /p get :n plane solidifyat pop }
        { :segs1 :contact withradius radius sides prism } ifelse
        :F /p get :out plane clipmesh pop volume } ifelse
    } forall add density mul 1000 div
  } { null } ifelse !umass
  realtime !t_measure
  :F << /bblocked :bblocked /ablocked :ablocked /contact_radius :contact /uniform_mass :umass /t_measure :t_measure >>
    { put :F } forall pop
} def

"frame_write.gml" run

% lines lo hi frame_keepone -> lines pieces struts: the piece with the most struts, and what went
/frame_keepone {
  usereg !hi !lo
  :lo :hi keepconnected !s1 !p1
  :lo :hi keeplargest :s1 add exch :p1 add exch
} def

% bool message frame_need: refuses the run (exit status 2) with message unless bool is true.
/frame_need { exch { pop } { refuse } ifelse } def
% bool /name message frame_param: refuses parameter name unless bool is true, in one line:
% "-D cell=0: cell must be a positive number of mm (default 10)" (refuseparam).
/frame_param { 3 -1 roll { pop pop } { refuseparam } ifelse } def

% segs p n out solid lo hi cell across frame_solid -> segs mesh stats cert: the struts joined into one
% solid, ends on the plane (p, n) flat, then cut at it (clipmesh keeps the side opposite out,
% the normal towards the other half: struts lying in the plane keep their half on this side, and
% nothing reaches past the plane but the across feelers, lines: clipmeshkeep), with the clearance certified on the solid itself (clearanceof:
% every surface triangle clears the artefact by the distance's Lipschitz bound, refined where
% needed). The sleeves and caps are within each strut's radius of centre lines that keep it
% plus clearance; only node hulls can bulge nearer. Where a triangle cannot be certified, the
% node hulls holding those points (each lies in a ball B(c, R) that solidifyat reports) are cut
% out - their struts end apart, capped - and the half is rebuilt, at most four times, rid of what
% the cuts left apart.
/frame_solid {
  usereg !across !c !hi !lo !solid !out !n !p !segs
  0 !cut 0 !rounds 0 !lpieces 0 !lstruts
  :segs maxradius radius max !rmax
  % struts cut for clearance may leave a piece that touches the box apart from the rest: a half
  % that was one piece keeps its largest (Nefertiti at 300 mm, 10 mm cells: a 60-triangle piece
  % 4 mm off the summit), else the pieces that touch the box
  :segs :lo :hi keeplargest pop exch pop 0 eq { { frame_keepone } } { { keepconnected } } ifelse !keep
  % What cannot be printed is refused: a strut thinner than min_radius (an unset end has radius).
  radius :segs radii { aload pop dup 0 le { pop radius } if exch dup 0 le { pop radius } if min min } forall !rmin
  :rmin min_radius ge
    "a strut of radius " :rmin 2 fixed concat " mm is thinner than min_radius (" concat min_radius 2 fixed concat
    " mm), the thinnest that prints; use a larger radius or set -D min_radius=..." concat frame_need
  {
    :segs radius sides :p :n plane solidifyat !stats !m
    :across length 0 gt { :m :p :out plane :across clipmeshkeep } { :m :p :out plane clipmesh } ifelse !clip !m
    :rounds 1 add !rounds
    :m :solid clearance clearanceof !cert
    :cert /certified get :rounds 4 ge or { exit } if
    :stats /node_bounds get :cert /failing get ballsholding !bad
    :bad length 0 eq { exit } if
    :cut :bad length add !cut
    % 1.5 rmax past each ball (R >= rmax): the new ends of struts 60 degrees apart or more (the octet's
    % least) lie over 2 rmax from each other's axes, so solidify caps them apart, not as one new hull.
    :segs :bad :rmax 1.5 mul cutballs :lo :hi :keep :lstruts add !lstruts :lpieces add !lpieces !segs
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

% kept solid p n d lo hi keep frame_halves -> below above info: the eroded lines split by the
% plane (p, n), each half demoulded (base: nothing of the solid below along -n within d;
% summit: nothing above along +n) and rid of loose pieces by keep (lines lo hi -> lines pieces
% struts: keepconnected, or frame_keepone).
/frame_halves {
  usereg !keep !hi !lo !d !n !p !solid !kept
  :kept :p :n plane split !above !below
  :below :solid :n neg :d demould !bdm !below
  :above :solid :n :d demould !adm !above
  :below :lo :hi :keep !bstruts !bpieces !below
  :above :lo :hi :keep !astruts !apieces !above
  :below :above
  << /base_demould :bdm /summit_demould :adm /bpieces :bpieces /bstruts :bstruts /apieces :apieces /astruts :astruts >>
} def
