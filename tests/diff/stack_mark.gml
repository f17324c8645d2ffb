% mark cleartomark counttomark and [ ]
mark counttomark = pop
mark 1 2 3 counttomark = cleartomark count =
1 mark 2 mark 3 4 counttomark = cleartomark counttomark = cleartomark pstack clear
mark pstack clear
mark mark mark count = clear
0 mark 1 2 cleartomark pstack clear
[ ] ==
[1 2 3] ==
[ 1 2 3 count ] ==
[ 1 [ 2 [ 3 ] ] ] ==
[ 1 2 add 3 4 mul ] ==
mark 5 6 counttomark 1 add copy pstack clear
[ mark ] length =
[ 1 2 3 counttomark ] ==
1 2 [ 3 4 ] 5 pstack clear
[ "a" /b 3.5 null true ] ==
[ 1 2 3 ] length =
mark 10 20 30 ] ==
