% search pairs with nested loops; exit leaves only the inner loop, a flag ends the outer one
/found false def
1 1 9 {
  /i exch def
  1 1 9 {
    /j exch def
    i j mul 42 eq { /found true def exit } if
  } for
  found { exit } if
} for
i = j = found =
% expect: 6
% expect: 7
% expect: true
