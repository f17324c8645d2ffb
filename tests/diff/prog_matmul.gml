% matrix multiplication with nested arrays
/matrix { % rows cols -> matrix of zeros
  /c exch def [ exch { [ c { 0 } repeat ] } repeat ] } def
/rows { length } def /cols { 0 get length } def
/mmul { % A B -> A*B
  /B exch def /A exch def
  /C A rows B cols matrix def
  0 1 A rows 1 sub { /i exch def
    0 1 B cols 1 sub { /j exch def
      0 0 1 A cols 1 sub { /k exch def A i get k get B k get j get mul add } for
      C i get exch j exch put } for } for C } def
/A [ [1 2 3] [4 5 6] ] def
/B [ [7 8] [9 10] [11 12] ] def
A B mmul ==
B A mmul ==
/I [ [1 0 0] [0 1 0] [0 0 1] ] def
B A mmul I mmul ==
[ [0.5 0] [0 2] ] [ [2 4] [6 8] ] mmul ==
% a power of a matrix: Fibonacci numbers
/F [ [1 1] [1 0] ] def
F 1 1 9 { pop F mmul } for ==
% the transpose
/transpose { /M exch def [ 0 1 M cols 1 sub { /j exch def [ M { j get } forall ] } for ] } def
A transpose == A transpose transpose A eq = A B transpose transpose mmul ==
