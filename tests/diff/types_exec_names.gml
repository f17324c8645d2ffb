% executable names, arrays and strings
/double { 2 mul } def
5 /double cvx exec ==
5 "double" cvn cvx exec ==
[ 5 /double cvx ] cvx exec ==
"5 double 1 add" cvx exec ==
/n cvx xcheck = /n xcheck =
/p [ 1 /add cvx ] cvx def 41 p ==
/p load type == /p load xcheck = /p load length ==
% an executable array inside an array is pushed, not run
[ { 1 2 add } ] 0 get exec ==
{ { 1 } } exec exec ==
% names in a literal array are not looked up
[ /double 7 ] 0 get type == [ 1 double ] ==
% a procedure stored under a name runs when the name runs, unless loaded
/q { "ran" } def q = /q load type ==
% cvlit stops execution
/q load cvlit exec type ==
% a string executed as code
"[ 1 2 3 ] length" cvx exec ==
"(1,2)" length ==
