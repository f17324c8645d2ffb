% frame.gml's stages called one by one over a frame dictionary, as at the REPL: the unit cell is
% tiled over the box (3 cells along the amphora's longest side), carved per segment, each strut
% given its radius and eroded (every end radius + clearance from the artefact), and split; a stage can be replaced (here the lattice: one strut through the
% amphora, carved away inside it).
/cells 3 default
"lib/frame.gml" run
"lib/cells.gml" run
/lattice_cell cell_cubic def
<< /t0 realtime /parameters frame_parameters >> !F
:F frame_check :F frame_load :F frame_box
:F /ncell get ==
:F frame_lattice :F /lines get length ==
:F /lines get radii 0 get ==
:F frame_carve :F /solid get [ :F /kept get segments { aload pop } forall ] distanceto 100 exch { min } forall 1.75 0.001 sub ge ==
:F frame_split :F /below get length 0 gt :F /above get length 0 gt and ==
frame_stages length ==
/frame_lattice { usereg !G :G /lines [ [ (0,0,-20) (0,0,140) ] ] lines 0.5 fillradius put  :G /carve { carvesegs } put } def
:F frame_lattice :F frame_carve :F /kept get segments length ==
% expect: (3,3,3)
% expect: 144
% expect: [0.75 0.75]
% expect: true
% expect: true
% expect: 12
% expect: 2
