% 2x2 and 3x3 matrix products with nested arrays
/mmul { % A B -> A*B
  /B exch def /A exch def /n A length def
  [ 0 1 n 1 sub { /i exch def
    [ 0 1 n 1 sub { /j exch def
      0 0 1 n 1 sub { /k exch def A i get k get B k get j get mul add } for
    } for ]
  } for ]
} def
[[1 2] [3 4]] [[5 6] [7 8]] mmul ==
[[1 0 0] [0 1 0] [0 0 1]] [[2 3 4] [5 6 7] [8 9 10]] mmul ==
% expect: [[19 22] [43 50]]
% expect: [[2 3 4] [5 6 7] [8 9 10]]
