% for with integer bounds and increments
0 1 5 { = } for
1 2 10 { == } for
10 -3 0 { == } for
5 1 4 { "never" = } for
4 -1 5 { "never" = } for
3 1 3 { "once" = } for
0 1 1 100 { add } for ==
0 1 -1 -100 { add } for ==
[ 0 5 25 { } for ] ==
[ 1 1 3 { 1 1 3 { 1 index mul } for pop } for ] ==
1 1 5 { type } for pstack clear
-3 1 3 { dup mul } for pstack clear
0 2147483647 2147483647 { } for pstack clear
