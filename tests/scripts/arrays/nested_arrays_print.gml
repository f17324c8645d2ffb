% nested arrays and procedures print recursively with ==
[1 [2 [3 "x"]] {4 add} /n] ==
% expect: [1 [2 [3 "x"]] {4 add} /n]
