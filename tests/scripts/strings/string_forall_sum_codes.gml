% summing character codes with forall
0 "AB" {add} forall =
% expect: 131
