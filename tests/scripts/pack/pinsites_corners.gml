% pinsites: three pins near three corners of the plane z = 0 of a 40 mm box whose halves have
% nodes 10 mm under and over it everywhere (lines along x), and a blocking pad at the fourth
% corner, where a pin of a turned summit would come (the box is square: quarter turns too). A
% keep larger than the box leaves no room: refused with the reason.
"cube.inc" run
/cube unitcube (-0.5,-0.5,-0.5) translate def
/rows { !z [ -20 5 20 { !y [ (-20,0,0) :y putY :z putZ (20,0,0) :y putY :z putZ ] } for ] lines } def
{ usereg
  -10 rows 10 rows cube << /plane (0,0,0) (0,0,1) plane /lo (-20,-20,-20) /hi (20,20,20) /step 5 /keep 4
    /minrun 8 /count 3 /block 1 /pad 2 /pin 1 >> pinsites
  dup length == dup { 3 get } forall == == == ==
  0 get 0 get ==
  -10 rows 10 rows cube << /plane (0,0,0) (0,0,1) plane /lo (-20,-20,-20) /hi (20,20,20) /step 5 /keep 30
    /minrun 8 /count 3 /block 1 /pad 2 /pin 1 >> pinsites
} exec
% expect: 4
% expect: true
% expect: false
% expect: false
% expect: false
% expect: (-15,-15,0)
% expect error: rangecheck in 'pinsites'
