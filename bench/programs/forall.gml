% forall.gml: sums a 1000-element array with forall, many times.
/a 1000 array def
0 1 999 { a exch dup put } for
0 60000 { a { add } forall } repeat =
