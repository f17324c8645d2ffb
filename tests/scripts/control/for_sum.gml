% sum 1..100 with for
0 1 1 100 {add} for =
% expect: 5050
