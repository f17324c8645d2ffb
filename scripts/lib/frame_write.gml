% frame_write.gml: the last stages of frame.gml (see there): frame_write, the files and the
% report, and frame_table, the table on stdout.

% frame frame_write: STEM_base.stl, STEM_summit.stl, STEM_frame.glb, STEM_frame.3mf,
% STEM_preview.png, STEM_report.json and STEM_report.html in outdir; /parts, /report, /prefix.
/frame_write {
  usereg !F
  :F /t0 get !t0  :F /stem get !stem  :F /path get !path  :F /mesh get !mesh  :F /solid get !solid
  :F /holes get !holes  :F /amin get !amin  :F /amax get !amax
  :F /base get !base  :F /summit get !summit  :F /below get !below  :F /above get !above
  :F /bstats get !bstats  :F /astats get !astats  :F /bcert get !bcert  :F /acert get !acert
  :F /hinfo get !hinfo  :F /p get !p  :F /n get !n  :F /best get !best  :F /tried get !tried
  :F /bblocked get !bblocked  :F /ablocked get !ablocked  :F /lo get !lo  :F /hi get !hi
  :F /cell get !c  :F /ncell get !ncell  :F /d get !d  :F /reach get !reach
  :bcert /measured_mm get !bclear  :acert /measured_mm get !aclear
  :bclear :aclear min !clear
  :hinfo /bpieces get !bpieces :hinfo /bstruts get !bstruts :hinfo /apieces get !apieces :hinfo /astruts get !astruts
  :tried 0 get /support_mm get !midsup
  split_at "auto" eq { 0.5 } { split_at } ifelse !at0
  :F /t_load get !t_load  :F /t_bvh get !t_bvh  :F /t_rays get !t_rays  :F /t_clip get !t_clip
  :F /t_carve get !t_carve  :F /t_erode get !t_erode  :F /t_split get !t_split  :F /t_loose get !t_loose
  :F /t_struts get !t_struts  :F /t_measure get !t_measure
  outdir "/" concat :stem concat !prefix
  [ [ "base" :base :below :bstats :bpieces :bstruts :bclear :bblocked :n :hinfo /base_demould get :F /bacross get :summit ]
    [ "summit" :summit :above :astats :apieces :astruts :aclear :ablocked :n neg :hinfo /summit_demould get :F /aacross get :base ] ] !halves
  % for a print service: both halves as named, coloured objects in millimetres, first: savescene
  % zips a 3MF on a second thread while the other files are written
  "write 3mf" 0.25 progress
  [ [ "base" :base (0.85,0.55,0.2) ] [ "summit" :summit (0.2,0.5,0.85) ] ] :prefix "_frame.3mf" concat savescene
  [ :halves { aload pop !other !xl !dm !pull !blocked !hclear !lstruts !lpieces !stats !segs !m !name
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
      % the across feelers past the plane, and how far the other half keeps from them (their prisms)
      :xl length 0 gt {
        :xl radius sides prism :other clearance clearanceof !xc
        << /struts :xl length /past_plane_mm :past /distance_mm get /past_plane_mm3 :past /volume_mm3 get
           /other_half_clearance_mm :xc /measured_mm get /other_half_clearance_guaranteed :xc /certified get >>
      } { null } ifelse !xinfo
      :m bbox exch sub dup getX exch dup getY exch getZ mul mul !boxvol
      :vol density mul 1000 div !mass
      << /name :name /file :file /triangles :m length /volume_mm3 :vol
         /fill_fraction :vol :boxvol div /mass_g :mass /cost :mass price mul /struts :segs length
         /loose_pieces_removed :lpieces /loose_struts_removed :lstruts
         /nodes :stats /nodes known { :stats /nodes get } { 0 } ifelse
         /fallback_nodes :stats /fallback_nodes known { :stats /fallback_nodes get } { 0 } ifelse
         /solid :stats
         /min_clearance_mm :hclear
         /past_plane_mm :past /distance_mm get /past_plane_mm3 :past /volume_mm3 get /across :xinfo
         /removable :blocked 0 eq /blocked_vertices :blocked /artefact_moves :pull
         /demould << /struts_trimmed :dm /trimmed get /struts_removed :dm /removed get /length_removed_mm :dm /length_removed_mm get >>
         /timings_ms << /write :t_w0 :t_ws sub /volume :t_w1 :t_w0 sub >> >>
      dup :vinfo { put dup } forall pop
  } forall ] !parts
  :parts { !q :q frame_pieces 1 gt {
      "the " :q /name get concat " comes out as " concat :q frame_pieces 0 fixed concat
      " separate pieces, not one part: print them apart, or change the cell, radius or split (see parts/solid/pieces in the report)" concat warn
  } if } forall
  :prefix "base" :F /bedb get pack_write_pieces :prefix "summit" :F /beda get pack_write_pieces concat !pieceinfo
  "write glb" 0.29 progress
  % the artefact coloured by how far it lies from the nearest strut (pack_bands)
  [ [ "base" :base (0.85,0.55,0.2) ] [ "summit" :summit (0.2,0.5,0.85) ] :below :above :mesh :solid :reach :c pack_bands ]
    :prefix "_frame.glb" concat savescene
  "preview" 0.78 progress
  % the preview: the summit lifted off along its pull direction +n by 0.6 of the box's height
  % along n, seen with n up, so the cavity, the artefact in it and both halves show apart
  [ [ "base" :base (0.85,0.55,0.2) ] [ "summit" :summit :n :hi :lo sub :n dot abs 0.6 mul mul translate (0.2,0.5,0.85) ]
    [ "artefact" :mesh (0.9,0.9,0.85) ] :n :hi :lo sub :n dot abs 0.6 mul mul :F /blabel get :F /alabel get pack_label_parts ]
    :F /blabel get :base :n pack_preview_camera [ 800 600 ] :prefix "_preview.png" concat render
  :F /blabel get :base :n :prefix pack_label_closeup
  << /artefact << /path :path /triangles :mesh length /bbox_mm [ :amin :amax ] >>
     /parameters frame_parameters
     /orientation :F /orient get /pins :F /pininfo get /label << /base :F /blabel get /summit :F /alabel get >>
     /coverage :F /coverage get
     /bed << /size_mm bed "" eq { null } { bed bedsize } ifelse /cuts << /base :F /bcuts get /summit :F /acuts get >> /pieces :pieceinfo >>
     /parts :parts
     /struts :below length :above length add
     /min_clearance_mm :clear
     % what lies past the plane but the across feelers (clipmeshkeep keeps nothing else there)
     /halves_overlap_mm3 0 :parts { dup /across get null eq { /past_plane_mm3 get } { pop 0 } ifelse add } forall
     /clearance_guaranteed :bcert /certified get :acert /certified get and
     /clearance_lower_bound_mm :bcert /lower_bound_mm get :acert /lower_bound_mm get min
     /erosion_mm :d
     /split << /point :p /normal :n /axis :best /axis get /at :best /at get /chosen split_at "auto" eq split_axis "auto" eq or :F /refit known { :F /refit get /kept get "auto" eq or } if
                /refit :F /refit known { :F /refit get } { null } ifelse >>
     /support << /rule "strut centre line within reach_mm of the artefact, after demoulding and loose-piece removal"
                 /reach_mm :reach /support_mm :best /support_mm get /reference_plane_mm :midsup
                 /reference_plane << /axis :tried 0 get /axis get /at :at0 >> /planes_built :tried length
                 /tried :tried >>
     /solid << /hole_loops :holes /loops get /cap_area_mm2 :holes /cap_area_mm2 get /surface_area_mm2 :holes /surface_area_mm2 get
               /ambiguous :holes /ambiguous get /cracks_left :holes /cracks get >>
     /lattice << /source /lattice_make where { pop "code" } { /lattice_cell where { pop "unit cell" } { "rays" } ifelse } ifelse
                 /field /lattice_field where { pop true } { false } ifelse
                 /contact_radius_mm :F /contact_radius get /max_radius_mm :F /rmax get
                 /mass_g 0 :parts { /mass_g get add } forall
                 /uniform_mass_g :F /uniform_mass get dup null eq { pop 0 :parts { /mass_g get add } forall } if >>
     /cells_per_axis :ncell  /cell_mm :c
     /seconds realtime :t0 sub 1000 div
     /timings_ms << /load :t_load :t0 sub /bvh :t_bvh :t_load sub /rays :t_rays :t_bvh sub /clip :t_clip :t_rays sub
                    /carve :t_carve :t_clip sub /erode :t_erode :t_carve sub /split :t_split :t_erode sub
                    /loose :t_loose :t_split sub /struts :t_struts :t_loose sub /measure :t_measure :t_struts sub /write_volume_clearance realtime :t_struts sub >>
  >> dup !report :prefix "_report.json" concat writejson
  :F /parts :parts put  :F /report :report put  :F /prefix :prefix put  :F /clear :clear put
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
} def

% frame frame_table: the table on stdout.
/frame_table {
  usereg !F
  :F /parts get !parts  :F /report get !report  :F /prefix get !prefix  :F /clear get !clear
  :F /path get !path  :F /stem get !stem  :F /best get !best
  :F /bblocked get !bblocked  :F /ablocked get !ablocked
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
  :parts { dup /across get null eq { pop } { /across get !x
      "  across feelers: " print :x /struts get 0 fixed print " struts reach up to " print :x /past_plane_mm get 2 fixed print
      " mm past the plane, " print :x /other_half_clearance_mm get 3 fixed print " mm from the other half\n" print
  } ifelse } forall
  :F /orient get :F /pininfo get pack_table
  /lattice_field where { pop
    :report /lattice get !lat
    "  lattice field: contact radius " print :lat /contact_radius_mm get 3 fixed print " mm, mass " print :lat /mass_g get 2 fixed print
    " g; uniform at the contact radius " print :lat /uniform_mass_g get 2 fixed print " g (" print
    :lat /mass_g get :lat /uniform_mass_g get div 1 sub 100 mul 1 fixed print " %)\n" print
  } if
  "  min clearance " print :clear 3 fixed print " mm (" print :report /clearance_guaranteed get { "guaranteed >= " clearance 3 fixed concat } { "NOT guaranteed" } ifelse print
  "); removable: base " print :bblocked 0 eq { "yes" } { "NO" } ifelse print
  ", summit " print :ablocked 0 eq { "yes" } { "NO" } ifelse print
  "\n  split " print :best /axis get print " at " print :best /at get 2 fixed print
  ", support " print :best /support_mm get 0 fixed print " mm; " print
  :report /seconds get 2 fixed print " s; wrote " print :prefix print "_{base,summit}.stl, _frame.glb, _frame.3mf, _preview.png, _report.json, _report.html\n" print
} def

% part frame_pieces -> n: the closed shells in a part's solid (1 when joints=prism: no count)
/frame_pieces { /solid get dup /pieces known { /pieces get } { pop 1 } ifelse } def

% string width frame_pad -> string padded on the left to width
/frame_pad {
  usereg !w !s
  :w :s length sub dup 0 gt { string 0 1 2 index length 1 sub { 1 index exch 32 put } for :s concat } { pop :s } ifelse
} def
