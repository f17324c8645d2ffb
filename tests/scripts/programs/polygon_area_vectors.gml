% the area and perimeter of a polygon with vector operators (shoelace via cross products)
/poly [(0,0,0) (4,0,0) (4,3,0) (0,3,0)] def
/n poly length def
/area 0 def /perim 0 def
0 1 n 1 sub {
  /i exch def /p poly i get def /q poly i 1 add n mod get def
  /area p q cross getZ area add def
  /perim p q dist perim add def
} for
area 2 div = perim =
% expect: 12.0
% expect: 14.0
