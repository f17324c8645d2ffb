% quicksort, recursive, building new arrays (functional style)
/qsort { % array -> sorted array
  dup length 1 le { } {
    /arr exch def
    /p arr 0 get def
    /rest arr 1 arr length 1 sub getinterval def
    [ rest { dup p lt { } { pop } ifelse } forall ]
    [ rest { dup p ge { } { pop } ifelse } forall ]
    % the names are global: save p for after the recursion
    p 3 1 roll
    qsort exch qsort exch
    3 -1 roll [ exch ] exch
    % left [p] right -> concatenated
    /r exch def /mid exch def /l exch def
    [ l aload pop mid aload pop r aload pop ]
  } ifelse } def
[ 5 3 8 1 9 2 7 4 6 0 ] qsort ==
[ 3 3 3 1 1 ] qsort ==
[ ] qsort == [ 42 ] qsort ==
% a pseudo-random array of 100
1234 srand [ 100 { rand 1000 mod } repeat ] qsort
dup length == dup 0 get == dup 99 get ==
% check it is ordered
true exch dup 0 get exch { 2 copy gt { exch pop false exch } if exch pop } forall pop ==
