% exec if ifelse
true { "yes" = } if
false { "no" = } if
true { 1 } { 2 } ifelse ==
false { 1 } { 2 } ifelse ==
1 2 lt { "lt" } { "ge" } ifelse =
{ 1 2 add } exec ==
3 exec == "str" exec == /lit exec == [1 2] exec ==
/sq { dup mul } def 7 /sq load exec ==
3 /sq cvx exec pstack clear
5 /sq cvx exec ==
{ { { 42 } exec } exec } exec ==
/x 0 def true { /x 1 def true { /x 2 def } if } if x ==
0 [ true false true true ] { { 1 add } if } forall ==
/sign { dup 0 gt { pop 1 } { 0 lt { -1 } { 0 } ifelse } ifelse } def
-5 sign == 0 sign == 9 sign ==
{ } exec count ==
true {} if false {} {} ifelse count ==
