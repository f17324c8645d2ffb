% a script within --max-steps finishes normally
% args: --max-steps 100000
0 1 1 100 {add} for =
% expect: 5050
