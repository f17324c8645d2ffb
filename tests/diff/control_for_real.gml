% for with real bounds and increments, and negative ones
0 0.5 2 { == } for
0.0 1 3 { == } for
0 1 2.5 { == } for
1 -0.25 0 { == } for
0 0.1 0.5 { == } for
2.5 -1 -1 { == } for
-1 0.5 1 { type } for pstack clear
0 1.5 6 { } for pstack clear
[ 0.0 0.2 1 { } for ] length ==
[ 1 -0.125 0 { } for ] length ==
% an integer init and increment with a real limit gives integer values in gs
0 1 2.5 { type == } for
1 1 3.0 { == } for
0 0 0.125 1 { add } for ==
1 0.5 0 { "never" = } for
0 -0.5 1 { "never" = } for
10 -2.5 0 { 100 exch sub } for pstack clear
