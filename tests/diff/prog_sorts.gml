% bubble sort and insertion sort, in place
/data [ 31 4 15 9 26 5 35 8 97 93 23 84 62 64 33 83 27 95 2 88 ] def
/bubble { % array -> array
  /a exch def
  a length 1 sub -1 1 {
    /hi exch def
    0 1 hi 1 sub {
      /j exch def
      a j get a j 1 add get gt {
        a j get a j a j 1 add get put a j 1 add 3 -1 roll put
      } if
    } for
  } for a } def
/insertion { % array -> array
  /b exch def
  1 1 b length 1 sub {
    /i exch def /key b i get def /j i 1 sub def
    { j 0 lt { exit } if b j get key le { exit } if
      b j 1 add b j get put /j j 1 sub def } loop
    b j 1 add key put
  } for b } def
data 20 array copy bubble ==
data 20 array copy insertion ==
[ 3 1 2 ] bubble == [ ] insertion == [ 1 ] bubble == [ 5 4 3 2 1 ] insertion ==
[ 2.5 -1 0 3.25 -7.5 1 ] insertion ==
% the original is untouched
data ==
% sorting strings
[ "pear" "apple" "fig" "banana" "cherry" "apple" ] insertion ==
