% pack.gml: what packaging asks of a frame beyond the fit (issue 21), for frame.gml:
%   up        the scan turned before framing: x, y, z, -x, -y, -z (that axis of the file points
%             up), or auto (the turn with the most support; ties go to the one that stands best)
%   pins      registration pins on the parting plane: 0 (none) or 3 to 6, on the base, with
%             sockets in the summit, placed so the summit seats one way only
%   pin_tolerance  radial gap between a pin and its socket, mm (a print tolerance)
%   bed       a printer's bed, "250x210x210" (mm): a half larger is cut into pieces that fit,
%             joined by pins and sockets as the halves are ("" : no bed)
%   label     text embossed on the front face of both halves (the face the preview shows), 5 mm
%             tall, in font.gml's single-stroke font, each stroke a strut
% frame.gml calls pack_check with the other parameter checks, pack_turn on the artefact in mm,
% pack_pads on the halves' segments, pack_pins on the solid halves, pack_unpinned when it
% measures what lies past the plane.

/pack_defaults [ /up "z" /pins 3 /pin_tolerance 0.2 /label "" /bed "" ] def
0 2 pack_defaults length 1 sub { pack_defaults exch 2 getinterval aload pop 1 index where { pop pop pop } { default } ifelse } for

"font.gml" run

/pack_ups [ "z" "-z" "y" "-y" "x" "-x" ] def

/pack_check {
  pack_ups [ "auto" ] concat false exch { up eq or } forall /up "up must be x, y, z, -x, -y, -z or auto" frame_param
  pins type /integertype eq { pins 0 eq pins 3 ge pins 6 le and or } { false } ifelse /pins "pins must be 0 (none) or a whole number from 3 to 6" frame_param
  pin_tolerance 0 ge pin_tolerance 1 le and /pin_tolerance "pin_tolerance must be 0 to 1 mm" frame_param
  label type /stringtype eq { label font_missing length 0 eq label length 60 le and } { false } ifelse
    /label "label must be text of at most 60 characters: 0-9, A-Z, a-z, full stop, slash, space" frame_param
  bed type /stringtype eq { bed "" eq { true } { mark { bed bedsize pop } stopped { cleartomark false } { pop true } ifelse } ifelse } { false } ifelse
    /bed "bed must be the printer's bed in mm as 250x210x210" frame_param
} def

% mesh pack_estimate -> support: the quick estimate split_at=auto ranks planes by (partingplanes:
% strut length within reach of the artefact after demoulding), best over the planes normal to
% split_axis (any axis with split_axis=auto), for the lattice frame_run would build round mesh.
/pack_estimate {
  usereg !mesh
  :mesh closeholes pop !solid
  :mesh bbox margin add !hi0 margin sub !lo0
  :hi0 :lo0 sub !bsize
  cells 0 gt { :bsize getX :bsize getY max :bsize getZ max cells div } { cell } ifelse !c
  :bsize getX :c div 1e-9 sub ceiling :bsize getY :c div 1e-9 sub ceiling :bsize getZ :c div 1e-9 sub ceiling vector3 !ncell
  :lo0 :hi0 add 0.5 mul !centre
  :centre :ncell :c mul 0.5 mul sub !lo  :centre :ncell :c mul 0.5 mul add !hi
  :c lattice_step mul !h  :ncell lattice_step div !N
  [ lattice_dirs { :lo :h :N 4 -1 roll frame_line_starts } forall ] :lo :hi clip :solid carve
  :solid radius clearance add erode !kept
  0 :kept :solid radius clearance add dup :c 0.5 mul add partingplanes {
    !cand split_axis "auto" eq { true } { :cand /axis get split_axis eq } ifelse { :cand /support get max } if
  } forall
} def

% mesh pack_turn -> mesh' info: the artefact turned by up (before anything else is done with it),
% and what the report says of it. With up=auto, each of the six turns is scored by pack_estimate;
% those within 5% of the best (the estimate moves that much with the lattice's phase alone) are
% ties, and of those the one with the largest footprint (it stands on its base) wins.
/pack_turn {
  usereg !mesh
  up "auto" eq {
    :mesh bbox exch sub dup getX exch dup getY exch getZ max max 0.01 mul 0.5 max !band
    [ pack_ups { !u :mesh :u turnmesh !m
        << /up :u /support_mm :m pack_estimate /footprint_mm2 :m :band footprint >> } forall ] !scores
    0 :scores { /support_mm get max } forall 0.95 mul !tie
    null :scores { !s :s /support_mm get :tie ge {
        dup null eq { pop :s } { dup /footprint_mm2 get :s /footprint_mm2 get lt { pop :s } if } ifelse
    } if } forall /up get !u
    << /up :u /chosen true /scores :scores /tie_within 0.05 /footprint_band_mm :band
       /rule "the most support (partingplanes' estimate); within 5% of it, the largest footprint" >>
  } {
    up !u << /up :u /chosen false >>
  } ifelse !info
  :info /turn :u turnof put
  :u "z" eq { :mesh } { :mesh :u turnmesh } ifelse :info
} def

% The pins' sizes for a cell of c mm: a pad (a thick strut, apothem pad: a fifth of the cell; at
% a quarter, its rings pushed its neighbours' so far out that solidify merged them into clusters
% too big to hull, on the teapot and the pig) under each pin and over each socket, the pin's
% apothem and height, the socket deeper than the pin is tall by the tolerance (at least 0.3 mm,
% so that the pin never holds the summit off the base). A pad is thick for /run (the socket's:
% its depth and 1 mm; the pin's and a blocker's: /prun), narrows to the strut radius over
% /taper and meets its node as a plain strut /thin long: its node's other struts keep their
% rings clear of the thick part, so solidify joins it as any strut (pack_pad).
/pack_sizes {
  usereg !c
  :c 0.2 mul 4 min !pad
  :c 0.25 mul 4 min 0.3 pin_tolerance max add !depth
  << /pad :pad /pin :pad 0.8 sub pin_tolerance sub /height :c 0.25 mul 4 min /depth :depth
     /run :depth 1 add /prun 1 /taper radius 2 mul /thin radius 4 mul >>
} def

% below above solid p n lo hi h c pack_pads -> below' above' info: with pins, each half's
% segments with a pad per pin (from the plane, straight for the socket's depth and more, then
% narrowing to the strut radius at the half's node on that column), and what the report says.
% When no places are found the halves go without pins, with a warning saying why.
/pack_pads {
  usereg !c !h !hi !lo !n !p !solid !above !below
  pins 0 eq { :below :above << /count 0 /why "-D pins=0" >> } {
    :c pack_sizes !sz
    :sz /pin get 0.5 lt {
      :below :above << /count 0 /why "the cell is too small for pins" >>
      "no registration pins: a cell of " :c 1 fixed concat " mm is too small for them (at least " concat
        1.3 pin_tolerance add 0.2 div 1 fixed concat " mm with pin_tolerance " concat pin_tolerance 2 fixed concat ")" concat warn
    } {
      :sz /pad get sides 180 exch div cos div !rp
      :rp 2 mul radius add clearance add !keep
      % mark: an operator's error leaves its operands on the stack, cleared with the mark
      mark { :below :above :solid << /plane :p :n plane /lo :lo /hi :hi /step :h /keep :keep
          /minrun :sz /run get :sz pack_padlength /minpin :sz /prun get :sz pack_padlength /count pins /block :sz /pin get radius add 0.1 sub /pad :rp /pin :sz /pin get >> pinsites } stopped {
        cleartomark $error /message get !why
        "no registration pins: " :why concat warn
        :below :above << /count 0 /why :why >>
      } {
        !sites pop
        [ :sites { aload pop { pop pop pop } { pop !qb !q [ :q :qb :sz /prun get :sz :rp pack_pad ] lines } ifelse } forall ] !bp
        [ :sites { aload pop !blk !qa pop !q [ :q :qa :blk { :sz /prun get } { :sz /run get } ifelse :sz :rp pack_pad ] lines } forall ] !ap
        :below :bp :lo :hi pack_padded :above :ap :lo :hi pack_padded
        << /count 0 :sites { 3 get { 0 } { 1 } ifelse add } forall
           /places [ :sites { dup 3 get { pop } { 0 get } ifelse } forall ]
           /blockers [ :sites { dup 3 get { 0 get } { pop } ifelse } forall ] /pin_apothem_mm :sz /pin get
           /socket_apothem_mm :sz /pin get pin_tolerance add /tolerance_mm pin_tolerance
           /pin_height_mm :sz /height get /socket_depth_mm :sz /depth get /pad_apothem_mm :sz /pad get
           /sides 32 /keyed true /box [ :lo :hi ] >>
        dup /count get 0 eq { dup /why "no place for a pin was found" put } if
      } ifelse
    } ifelse
  } ifelse
} def

% q end run sizes rp pack_pad -> [p q ra rb]...: a pad from q on the plane to the half's node end:
% thick (radius rp) for run, narrowing to the strut radius over the taper, then a plain strut to
% the node, the thin length at least (pinsites puts the node at pack_padlength or more): a
% segment's every clearance test in solidify uses its larger radius, so a pad thick near the
% node would push the node's rings out and merge it with its neighbours.
/pack_pad {
  usereg !rp !sz !run !e !q
  :e :q sub normalize !dir
  :q :dir :run mul add !m  :m :dir :sz /taper get mul add !m2
  [ :q :m :rp :rp ] [ :m :m2 :rp radius ] [ :m2 :e radius radius ]
} def
% run sizes pack_padlength -> mm: the least length of a pad thick for run
/pack_padlength { usereg !sz !run  :run :sz /taper get add :sz /thin get add } def

% segs [pad ...] lo hi pack_padded -> segs': the half's segments cleared round the pads (padclear:
% a stub beside a pad or a strut passing it would be hulled with it into a blob), rid of what
% that cut loose, and the pads added. Pads stand near the box's corners, so a piece cut loose
% there still touches the box: a half that was one piece keeps its largest (keeplargest), else
% the pieces that touch the box (keepconnected).
/pack_padded {
  usereg !hi !lo !pads !segs
  :segs :lo :hi keeplargest pop exch pop 0 eq { { keeplargest } } { { keepconnected } } ifelse !keep
  :segs :pads 0.5 padclear :lo :hi :keep pop pop
  :pads { joinlines } forall
} def

% base summit p n info pack_pins -> base' summit' info': the pins built on the base's flat face
% and the sockets into the summit's, at the places pack_pads chose.
/pack_pins {
  usereg !info !n !p !summit !base
  :info /count get 0 gt {
    0 !pv 0 !sv
    0 !failed
    :info /places get { !q
      % a face too small (its pad cut for clearance) leaves that pin out, with a warning
      mark { :base << /point :p /out :n /axis :n /centre :q /apothem :info /pin_apothem_mm get /height :info /pin_height_mm get
               /chamfer 0.3 /sides 32 /socket false /margin 0.4 >> addpin
             :summit << /point :p /out :n neg /axis :n /centre :q /apothem :info /socket_apothem_mm get /height :info /socket_depth_mm get
               /chamfer 0 /sides 32 /socket true /margin 0.4 >> addpin } stopped {
        cleartomark :failed 1 add !failed
        "registration pin at (" :q getX 1 fixed concat "," concat :q getY 1 fixed concat "," concat :q getZ 1 fixed concat
        ") left out: " concat $error /message get concat warn
      } {
        /volume_mm3 get :sv add !sv !s1 /volume_mm3 get :pv add !pv !b1 pop :b1 !base :s1 !summit
      } ifelse
    } forall
    :info /pins_volume_mm3 :pv put  :info /sockets_volume_mm3 :sv put  :info /pins_left_out :failed put
    :info /count :info /count get :failed sub put
    :info /count get 0 eq { :info /why "each pin was left out (the warnings say why)" put } if
  } if
  :base :summit :info
} def

% name mesh pack_unpinned -> mesh: the half as it was before its pins (what lies past the plane
% is measured on it: the pins stand in the summit's sockets, clear of it by the tolerance)
/pack_prepin << >> def
/pack_unpinned { exch pack_prepin exch 2 copy known { get exch pop } { pop pop } ifelse } def

% orient pins pack_table: the table's line on the turn and the pins
/pack_table {
  usereg !pi !or
  "  up " print :or /up get print :or /chosen get { " (auto)" print } if
  "; pins " print :pi /count get 0 gt {
    :pi /count get 0 fixed print ", tolerance " print :pi /tolerance_mm get 2 fixed print " mm" print
  } { "none (" print :pi /why get print ")" print } ifelse "\n" print
} def

% The label's sizes: letters 5 mm tall, strokes of radius 0.4 mm (0.8 mm lines: two perimeters
% of a 0.4 mm nozzle), standing proud of the face by the face's strut radius and a gap.
/pack_label_height 5 def
/pack_label_radius 0.4 def

% segs lo hi h p n lowside pack_label -> segs' info: the label's struts added to one half (the
% base when lowside, else the summit): on the front face (outward normal f: -y, or -x when the
% normal is along y), in a plane e = radius + label radius + 0.4 mm outside it, on a baseline
% along a row of the face's lattice nodes; posts from those nodes (every one under the text and
% one past each end) carry the baseline, and every glyph stands on it. The row is the one nearest
% the middle of the half's face where the posts' nodes are there.
/pack_label {
  usereg !low !n !p !h !hi !lo !segs
  label length 0 eq { :segs << /text "" >> } {
    (0,-1,0) !f  :f :n dot abs 0.9 gt { (-1,0,0) !f } if
    :f :n cross neg !right
    radius pack_label_radius add 0.4 add !e
    label pack_label_height font_strokes !w !strokes
    % the face's coordinates: along right (r), along n (t); the face lies at lo on f's axis
    :lo :hi add 0.5 mul !mid
    :lo :right dot :hi :right dot 2 copy min !r0 max !r1
    :lo :n dot :hi :n dot 2 copy min !t0 max !t1
    :p :n dot !tp
    :low { :t0 :tp } { :tp :t1 } ifelse !tb !ta
    :w :r1 :r0 sub 2 sub le {
      :mid :right dot :w 0.5 mul sub !xs  :xs :w add !xe
      % rows: grid levels t0 + k h inside [ta + 1, tb - height - 1], nearest the middle first
      [ 0 1 :t1 :t0 sub :h div round cvi { :h mul :t0 add !t
          :t :ta 1 add ge :t pack_label_height add 1 add :tb le and { :t } if } for ] !rows
      :ta :tb add pack_label_height sub 0.5 mul !tm
      :rows { :tm sub abs } pack_sortby !rows
      null !found
      :rows { !t :found null eq {
          % the face's grid points on row t from one cell before xs to one after xe
          [ 0 1 :r1 :r0 sub :h div round cvi { :h mul :r0 add !r
              :r :xs :h 2 mul sub ge :r :xe :h 2 mul add le and {
                :mid :right :mid :right dot neg :r add mul add :n :mid :n dot neg :t add mul add
                :f :lo :f dot :mid :f dot sub mul add
              } if } for ] !cand
          :segs :cand nodeson !there
          [ 0 1 :cand length 1 sub { !k :there :k get { :cand :k get } if } for ] !posts
          :posts length 2 ge { :posts 0 get :right dot :xs le :posts dup length 1 sub get :right dot :xe ge and } { false } ifelse {
            [ :t :posts ] !found } if
      } if } forall
      :found null eq {
        "no label: the front face of the " :low { "base" } { "summit" } ifelse concat
        " has no row of lattice nodes round the text to carry it" concat warn  :segs << /text label /placed false >>
      } {
        :found aload pop !posts !t
        % only the posts from the last one at or before xs to the first one at or after xe
        [ :posts { dup :right dot :xs le { } { pop } ifelse } forall ] dup length 1 sub get !pa
        [ :posts { dup :right dot :xe ge { } { pop } ifelse } forall ] 0 get !pb
        [ :posts { dup :right dot :pa :right dot ge 1 index :right dot :pb :right dot le and { } { pop } ifelse } forall ] !posts
        :f :e mul !out
        :pa :out add :right :pa :right dot neg :xs add mul add !o
        % the baseline from post to post, and the glyphs' strokes, in the label's plane
        [ 0 1 :posts length 2 sub { !k [ :posts :k get :out add :posts :k 1 add get :out add ] } for
          :strokes { aload pop !b !a
            [ :o :right :a getX mul add :n :a getY mul add  :o :right :b getX mul add :n :b getY mul add ]
          } forall ] !flat
        [ :posts { dup :out add pack_label_radius dup 4 array astore } forall
          :flat { aload pop pack_label_radius dup 4 array astore } forall ] lines !ls
        :segs :ls joinlines
        % for the preview only: the same strokes a little fatter, drawn dark over the half's own
        [ :flat { aload pop pack_label_radius 0.06 add dup 4 array astore } forall ] lines radius sides solidify !ink
        << /text label /placed true /face_normal :f /baseline_mm :t /left_mm :xs /width_mm :w /height_mm pack_label_height
           /stroke_radius_mm pack_label_radius /proud_mm :e /posts :posts length /strokes :strokes length
           /centre :o :right :w 0.5 mul mul add :n pack_label_height 0.5 mul mul add /ink :ink >>
      } ifelse
    } {
      "no label: the text is " :w 0 fixed concat " mm long, the face " concat :r1 :r0 sub 0 fixed concat " mm wide" concat warn
      :segs << /text label /placed false >>
    } ifelse
  } ifelse
} def

% array key pack_sortby -> array sorted by the key procedure, ascending (insertion sort: rows are few)
/pack_sortby {
  usereg !key !a
  [ :a { } forall ] !b
  1 1 :b length 1 sub { !i
    :b :i get !x  :x :key !kx  :i 1 sub !j
    { :j 0 lt { exit } if :b :j get :key :kx le { exit } if
      :b :j 1 add :b :j get put  :j 1 sub !j } loop
    :b :j 1 add :x put
  } for
  :b
} def

% lift blabel alabel pack_label_parts -> parts...: the labels' ink for the preview (the summit's
% lifted as the summit is), as [name mesh colour] parts
/pack_label_parts {
  usereg !al !bl !lift
  :bl /ink known { [ "base label" :bl /ink get (0.15,0.1,0.05) ] } if
  :al /ink known { [ "summit label" :al /ink get :lift translate (0.05,0.1,0.2) ] } if
} def

% blabel n distance pack_label_camera -> camera: the base's label seen square on from distance mm
/pack_label_camera {
  usereg !dd !n !bl
  :bl /centre get !c
  << /eye :c :bl /face_normal get :dd mul add /target :c /up :n /fov 30 >>
} def

% blabel base n prefix pack_label_closeup: STEM_label.png, the base's label seen square on from
% 100 mm, with its ink
/pack_label_closeup {
  usereg !prefix !n !base !bl
  :bl /ink known {
    [ [ "base" :base (0.85,0.55,0.2) ] [ "base label" :bl /ink get (0.15,0.1,0.05) ] ]
      :bl :n 100 pack_label_camera [ 800 400 ] :prefix "_label.png" concat render
  } if
} def

% blabel base n pack_preview_camera -> camera: the preview's (n up, the rest fitted), and with a
% label a close-up of it in the corner (360 x 120 px, the text across two thirds of it: in the
% whole view its 5 mm letters are a few pixels tall and cannot be read)
/pack_preview_camera {
  usereg !n !base !bl
  << /up :n >>
  :bl /ink known {
    dup /inset [ [ [ "base" :base (0.85,0.55,0.2) ] [ "base label" :bl /ink get (0.15,0.1,0.05) ] ]
      :bl :n :bl /width_mm get 1.5 mul 3 div 15 tan 2 mul div pack_label_camera [ 360 120 ] ] put
  } if
} def

% below above mesh solid p n lo hi h c reach pack_support -> below' above' info: the coverage of
% the artefact's surface by each half's struts (the share within reach, the largest distance to
% a strut's axis), then, while some of it lies farther than a cell from every strut of both
% halves, feelers: struts from the nearest nodes or struts towards those places (at most three
% rounds of up to 64 places each, first from the half on the place's side of the plane, then
% from the other), demoulded as the halves were and kept only where they stay joined to the
% frame. Then, for the places still past a cell, "across" feelers: struts of one half reaching past
% the plane into the other's side (the summit's down, the base's up) from starts 2 radius + 0.05 on
% its own side, kept clear of the pins' pads (pins: pack_pads' info, or null) seen along the
% normal; the other half's struts are cut back out of their swept path (demould against their
% prisms along the other half's way off, by 2 radius + clearance) and rid of loose pieces. The
% report says how far it got, and why not further; info's /across_lines [base summit] are the
% across feelers each half keeps (frame_solid keeps them past the plane).
/pack_support {
  usereg !pins !reach !c !h !hi !lo !n !p !solid !mesh !above !below
  << /reach :reach /cap :c 4 mul /solid :solid >> !copt
  << /base :below :mesh :copt coverage /summit :above :mesh :copt coverage
     /both :below :above joinlines :mesh :copt coverage >> !before
  radius clearance add !d
  % each half's feelers end where its way off would cut them (demould, as after them), and stay
  % on its side of the parting plane
  << /lo :lo /hi :hi /step :h /keep :d /radius radius /reach :reach /within :c 2 mul /goal :c /pull [ :solid :n neg :d ]
     /side [ :p :n ] >> !bopt
  << /lo :lo /hi :hi /step :h /keep :d /radius radius /reach :reach /within :c 2 mul /goal :c /pull [ :solid :n :d ]
     /side [ :p :n neg ] >> !aopt
  % pts swap feel -> info: feelers towards the places, each from the half on its side of the plane
  % (with swap from the other half: a place its own half cannot hold), demoulded as the halves
  % were and kept where they stay joined to the frame
  { !swap !pts
    [ :pts { dup :p sub :n dot 0 lt :swap xor { } { pop } ifelse } forall ] !bpts
    [ :pts { dup :p sub :n dot 0 lt :swap xor { pop } if } forall ] !apts
    :below :mesh :bpts :bopt feelers !binfo :solid :n neg :d demould pop !bf
    :above :mesh :apts :aopt feelers !ainfo :solid :n :d demould pop !af
    :below :bf joinlines :lo :hi keepconnected pop pop !below
    :above :af joinlines :lo :hi keepconnected pop pop !above
    :added :bf length :af length add add !added
    << /places :pts length /base :binfo /summit :ainfo /kept :bf length :af length add >>
  } !feel
  % face centres a little nearer than a cell too: a vertex of theirs may lie past it
  { :below :above joinlines :mesh << /limit :c 0.9 mul /most 64 /solid :solid >> unsupported } !far
  [ ] !rounds  0 !added
  0 1 2 { pop
    :far !pts
    :pts length 0 eq { exit } if
    :pts false :feel !own
    :far true :feel !other
    :rounds [ :own dup /other :other put ] concat !rounds
    :own /kept get :other /kept get add 0 eq { exit } if
  } for
  % across feelers (see above): the summit's first, then the base's, each towards the places then
  % still past a cell (a whole cell: a frame within one keeps its halves as they were)
  { :below :above joinlines :mesh << /limit :c /most 64 /solid :solid >> unsupported } !far
  :pins null eq { false } { :pins /places known } ifelse not { [ ] 0 } {
    :pins /places get :pins /blockers get concat
    :pins /pad_apothem_mm get :h add radius 2 mul add clearance add } ifelse !avoidr !avoid
  radius 2 mul clearance add !sweep
  [ ] !bacross [ ] !aacross  << /base 0 /summit 0 >> !xinfo
  [ [ "summit" :n ] [ "base" :n neg ] ] { aload pop !out !half
    :far !pts
    :pts length 0 gt {
      :half "base" eq { :below } { :above } ifelse !own  :half "base" eq { :above } { :below } ifelse !oth
      << /lo :lo /hi :hi /step :h /keep :d /radius radius /reach :reach /within :c 5 mul /goal :c /pull [ :solid :out :d ]
         /side [ :p :out neg ] /across [ :avoid :avoidr ] >> !xopt
      :own :mesh :pts :xopt feelers pop :solid :out :d demould pop !xf
      :xf length 0 gt {
        :oth :xf radius sides prism :out neg :sweep demould pop :lo :hi keepconnected pop pop !oth
        :own :xf joinlines :lo :hi keepconnected pop pop !own
        :half "base" eq { :own !below :oth !above :xf !bacross } { :own !above :oth !below :xf !aacross } ifelse
        :xinfo :half cvn :xf length put
        :added :xf length add !added
      } if
    } if
  } forall
  << /base :below :mesh :copt coverage /summit :above :mesh :copt coverage
     /both :below :above joinlines :mesh :copt coverage >> !after
  % the places still farther than a cell, and why: undercuts (a feeler would reach them but for
  % the half's way off the artefact); enclosed (no place within a cell, off the artefact, from
  % which either half could come off) and across (such places only on the other side of the
  % parting plane from the half that could come off there)
  :below :above joinlines :mesh << /limit :c /most 64 /solid :solid /mm true >> unsupported !left
  [ :left { dup 0 get :p sub :n dot 0 lt { } { pop } ifelse } forall ] !bleft
  [ :left { dup 0 get :p sub :n dot 0 lt { pop } if } forall ] !aleft
  [ :bleft { 0 get } forall ] :below :mesh 3 -1 roll :bopt feelers exch pop !bl
  [ :aleft { 0 get } forall ] :above :mesh 3 -1 roll :aopt feelers exch pop !al
  % per place left: where, how far from every strut, the half on its side, and why that half
  % holds it not (the feelers' outcome for it: enclosed, across, undercut, no straight feeler,
  % no start; reached: a feeler would reach it now, the rounds ran out)
  [ [ [ :bleft "base" :bl ] [ :aleft "summit" :al ] ] { aload pop !inf !half !pl
    0 1 :pl length 1 sub { !k
      << /at :pl :k get 0 get /mm :pl :k get 1 get /half :half /why :inf /outcomes get :k get >>
    } for
  } forall ] !places
  :bl /undercut get :al /undercut get add !under
  :bl /across get :al /across get add !across
  :bl /enclosed get :al /enclosed get add !enclosed
  :after /both get /max_mm get :c le { null } {
    "after " :rounds length 0 fixed concat :rounds length 1 eq { " round" } { " rounds" } ifelse concat " of feelers, " concat :after /both get /max_mm get 1 fixed concat
    " mm of the artefact's surface lie farther than a cell from every strut, at " concat :left length 0 fixed concat
    " places (at most 64 are counted); " concat
    :enclosed 0 fixed concat " of them are enclosed: no place within a cell of them, clear of the artefact, would let either half come off past a strut there (a hollow's inside, or a side facing another part, seen along the split; another axis may open them: -D split_axis=auto -D split_at=auto); " concat
    :across 0 fixed concat " could be held only from places across the parting plane from the half that could come off past them, and no across feeler (a strut of one half reaching past the plane) reaches them clear of the artefact, of the halves' ways off, of other struts and of the pins (another plane may reach them: -D split_at=auto); " concat
    "the others have a place a half could hold them from, but no straight feeler from its nodes or struts to it that keeps the clearance and stays clear of other struts" concat
  } ifelse !why
  :below :above
  << /reach_mm :reach /cell_mm :c /rule "distance from the artefact's vertices and face centres to the nearest strut's centre line; share: the area of faces whose centre is within reach_mm"
     /before :before /after :after /feelers_added :added /rounds :rounds /places_left :left length /places :places /undercuts :under /across :across /enclosed :enclosed /why :why
     /across_feelers :xinfo /across_lines [ :bacross :aacross ] >>
} def

% below above mesh solid reach c pack_bands -> parts...: the artefact for the GLB in four parts
% coloured by the distance to the nearest strut: within reach (green), within a cell (amber),
% farther (red), and the inner faces no strut can reach (grey)
/pack_bands {
  usereg !c !reach !solid !mesh !above !below
  :below :above joinlines :mesh << /limits [ :reach :c ] /solid :solid >> coveragebands aload pop !b3 !b2 !b1 !b0
  [ "artefact within reach" :b0 (0.35,0.75,0.35) ] [ "artefact within a cell" :b1 (0.95,0.7,0.2) ]
  [ "artefact beyond a cell" :b2 (0.85,0.2,0.2) ] [ "artefact inside" :b3 (0.6,0.6,0.6) ]
} def

% array pred pack_index -> the index of the first element for which pred is true (-1: none)
/pack_index { usereg !pred !a -1 0 1 :a length 1 sub { !k dup 0 lt { :a :k get :pred { pop :k } if } if } for } def

% v i pack_comp -> the i-th component of v
/pack_comp { usereg !i !v [ :v getX :v getY :v getZ ] :i get } def

% segs solid lo hi h c p n low pack_bedcuts -> segs' cuts (low: the base, below the plane p, n): with a bed, the planes that cut this half into
% pieces that fit it (the half's extent matched to the bed's sizes, largest to largest; planes
% evenly spaced, on grid levels), each with pins placed as the halves' are (pinsites, in a
% slab of the box four grid steps each side of the plane) and their pads added to the segments.
/pack_bedcuts {
  usereg !low !n !p !c !h !hi !lo !solid !segs
  % the half's part of the box: pins on a cut keep off the parting plane as off the box's faces
  % the frame's extent along the pull, for the pads' way-out check (pinsites /pull)
  [ (1,0,0) (0,1,0) (0,0,1) ] { :n dot abs 0.5 gt } pack_index !pax
  :lo :n dot !plo  :hi :n dot !phi
  :low { :hi :n :p :n dot :hi :n dot sub mul add !hi } { :lo :n :p :n dot :lo :n dot sub mul add !lo } ifelse
  bed "" eq { :segs [ ] } {
    bed bedsize !bedv
    :c pack_sizes !sz
    :segs bbox !bmax !bmin
    :bmax :bmin sub radius 2 mul add !ext
    [ 0 1 2 ] { :ext exch pack_comp neg } pack_sortby !axes
    :bedv { neg } pack_sortby !beds
    [ 0 1 2 { !k :axes :k get !ax :beds :k get !room
        :ext :ax pack_comp :room :sz /height get 2 mul sub 2 sub div ceiling cvi !np
        1 1 :np 1 sub { !j
          :bmin :ax pack_comp :ext :ax pack_comp :j mul :np div add !x
          :lo :ax pack_comp :x :lo :ax pack_comp sub :h div round :h mul add !x
          [ (1,0,0) (0,1,0) (0,0,1) ] :ax get !e
          [ :ax :x :e ]
        } for
    } for ] !planes
    [ :planes { aload pop !e !x !ax
        :lo :e :x :lo :ax pack_comp sub 4 :h mul sub mul add !slo
        :hi :e :x :hi :ax pack_comp sub 4 :h mul add mul add !shi
        :lo :e :x :lo :ax pack_comp sub mul add !pt
        :segs :pt :e plane split !sa !sb
        :sz /pad get sides 180 exch div cos div !rp
        mark { :sb :sa :solid << /plane :pt :e plane /lo :slo /hi :shi /step :h /keep :rp 2 mul radius add clearance add
            /minrun :sz /run get :sz pack_padlength /minpin :sz /prun get :sz pack_padlength /count 3 /block :sz /pin get radius add 0.1 sub /pad :rp /pin :sz /pin get
            /pull [ :pax :plo :phi :sz /run get 1 add 2 :h mul add ] >> pinsites } stopped {
          cleartomark $error /message get !why
          "a bed cut at " :x 1 fixed concat " mm has no joint: " concat :why concat warn
          << /axis :ax /at_mm :x /point :pt /normal :e /places [ ] /why :why >>
        } {
          !sites pop
          :segs [ :sites { aload pop { pop pop pop } { pop !qb !q [ :q :qb :sz /prun get :sz :rp pack_pad ] lines } ifelse } forall
            :sites { aload pop !blk !qa pop !q [ :q :qa :blk { :sz /prun get } { :sz /run get } ifelse :sz :rp pack_pad ] lines } forall ] :lo :hi pack_padded !segs
          << /axis :ax /at_mm :x /point :pt /normal :e /places [ :sites { dup 3 get { pop } { 0 get } ifelse } forall ]
             /blockers [ :sites { dup 3 get { 0 get } { pop } ifelse } forall ] /box [ :slo :shi ] >>
        } ifelse
    } forall ] !cuts
    :segs :cuts
  } ifelse
} def

% mesh cuts c pack_bedpieces -> [mesh ...]: the solid half cut at each plane (clipmesh, capped),
% with a pin on the lower piece's cut face and a socket in the upper one's at each place
/pack_bedpieces {
  usereg !c !cuts !mesh
  :cuts length 0 eq { [ :mesh ] } {
    :c pack_sizes !sz
    [ :mesh ] !pieces
    :cuts { !cut
      :cut /point get !pt :cut /normal get !e
      [ :pieces { !m :m :pt :e plane clipmesh pop :m :pt :e neg plane clipmesh pop } forall ]
      [ exch { dup length 0 eq { pop } if } forall ] !pieces
      0 !made
      :cut /places get { !q
        [ [ :e false :sz /pin get :sz /height get 0.3 ] [ :e neg true :sz /pin get pin_tolerance add :sz /depth get 0 ] ] {
          aload pop !ch !ht !ap !sock !o
          false !done
          [ :pieces { !m :done { :m } {
              mark :m << /point :pt /out :o /axis :e /centre :q /apothem :ap /height :ht /chamfer :ch /sides 32 /socket :sock /margin 0.4 >>
              { addpin } stopped { cleartomark :m } { pop exch pop true !done } ifelse
          } ifelse } forall ] !pieces
          :done { :made 1 add !made } if
        } forall
      } forall
      % a pin and a socket for each place
      :cut /joints_built :made 2 idiv put  :cut /joints_placed :cut /places get length put
    } forall
    :pieces
  } ifelse
} def

% prefix name pieces bed pack_write_pieces -> [dict ...]: with more than one piece, each written
% as STEM_NAME_piece_K.stl, with its size and whether it fits the bed (turned any way square to it)
/pack_write_pieces {
  usereg !pieces !name !prefix
  bed "" eq { [ ] } {
    bed bedsize { neg } pack_sortby !beds
    0 !k
    [ :pieces { !m
        :k 1 add !k
        :m bbox exch sub !sz
        [ :sz getX :sz getY :sz getZ ] { neg } pack_sortby !ss
        true 0 1 2 { !j :ss :j get :beds :j get le and } for !fits
        :m meshinfo !mi
        :prefix "_" concat :name concat "_piece_" concat :k 0 fixed concat ".stl" concat !file
        :pieces length 1 gt { :m :file savemesh } if
        << /half :name /file :pieces length 1 gt { :file } { null } ifelse /size_mm :sz /fits :fits
           /closed :mi /closed get /shells :mi /components get /volume_mm3 :m volume >>
    } forall ]
  } ifelse
} def
