% bubble sort of an array in place
/bubble {
  /a exch def
  a length 1 sub -1 1 {
    /hi exch def
    0 1 hi 1 sub {
      /i exch def
      a i get a i 1 add get gt {
        a i get a i 1 add get a exch i exch put a exch i 1 add exch put
      } if
    } for
  } for
  a
} def
[5 1 4 2 8 0 -3 7] bubble == [] bubble == [1] bubble ==
% expect: [-3 0 1 2 4 5 7 8]
% expect: []
% expect: [1]
