% cvlit cvx xcheck
1 xcheck = "s" xcheck = /n xcheck = [1] xcheck = {1} xcheck = null xcheck = true xcheck =
/add load xcheck = /n cvx xcheck = {1} cvlit xcheck = [1] cvx xcheck = "s" cvx xcheck =
1 cvx xcheck = 1 cvlit xcheck =
{1 2 add} cvlit == [1 2 /add cvx] cvx ==
[1 2 /add cvx] cvx exec ==
/n cvx == /n cvx cvlit ==
"1 2 add" cvx exec ==
"3 4 mul 5" cvx exec pstack clear
{ 1 } dup cvlit exch xcheck = xcheck =
/p { 7 } def /p load cvlit ==
/p load cvlit xcheck = /p load xcheck =
/n cvx cvlit xcheck =
1 cvx ==  2.5 cvx == true cvx exec ==
[ /dup cvx /mul cvx ] cvx 6 exch exec ==
