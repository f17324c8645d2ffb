% exit in an inner repeat leaves the outer for running
0 1 1 3 {
  pop
  0 { 1 add dup 4 eq {exit} if } loop
  add
} for =
% expect: 12
