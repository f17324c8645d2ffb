% padclear cuts out of the lines what comes nearer a pad than its radius, their own and the gap:
% a strut passing 1 mm from a pad of radius 2 loses 2 x sqrt(3.25^2 - 1) mm of its middle; the
% pad node's own strut and a far one are kept whole; a stub inside the pad's reach goes.
[ [ (-10,1,-2) (10,1,-2) 0.75 0.75 ] [ (0,0,-10) (5,0,-5) 0.75 0.75 ] [ (20,20,0) (30,20,0) 0.75 0.75 ]
  [ (0.5,0,-1) (1.5,0,-2) 0.75 0.75 ] ] lines !segs
[ [ [ (0,0,0) (0,0,-4) 2 2 ] [ (0,0,-4) (0,0,-10) 0.75 0.75 ] ] lines ] !pads
:segs :pads 0.5 padclear dup length ==
% what is left of the passing strut, and the other two, add up to 20 - 2 sqrt(3.25^2 - 1) + 7.071 + 10
segments 0 exch { aload pop dist add } forall 20 sub 3.25 dup mul 1 sub sqrt 2 mul add 1000 mul round cvi ==
:segs [ ] 0.5 padclear length ==
:segs :pads -1 padclear
% expect: 4
% expect: 17071
% expect: 4
% expect error: rangecheck in 'padclear'
