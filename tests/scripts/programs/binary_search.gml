% binary search in a sorted array
/bsearch { % array key -> index or -1
  /key exch def /arr exch def /lo 0 def /hi arr length 1 sub def -1
  { lo hi gt { exit } if
    /mid lo hi add 2 idiv def
    arr mid get key eq { pop mid exit } if
    arr mid get key lt { /lo mid 1 add def } { /hi mid 1 sub def } ifelse } loop
} def
/a [1 3 5 7 9 11 13] def
a 7 bsearch = a 1 bsearch = a 13 bsearch = a 4 bsearch =
% expect: 3
% expect: 0
% expect: 6
% expect: -1
