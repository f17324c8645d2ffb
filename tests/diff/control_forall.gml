% forall over arrays, strings, procedures and dictionaries (order-free results only)
[ 1 2 3 ] { = } forall
[ ] { "never" = } forall
[ 1 2.5 "s" /n [4] ] { type == } forall
"abc" { == } forall
"" { "never" = } forall
0 [ 1 2 3 4 ] { add } forall ==
0 "hello" { add } forall ==
{ 1 2 add } { == } forall
[ [ 1 2 ] [ 3 4 ] ] { { 10 mul } forall } forall pstack clear
% dictionaries: sum keys' lengths and values, count entries
/d << /a 1 /bb 2 /ccc 3 /dddd 4 >> def
0 d { exch pop add } forall ==
0 d { pop length add } forall ==
0 d { pop pop 1 add } forall ==
<< >> { "never" = } forall
/d2 5 dict def d2 /x 10 put d2 /y 20 put
0 d2 { exch pop add } forall ==
% forall over the array while changing it
/a [ 1 2 3 ] def a { 2 mul } forall pstack clear
/s "xyz" def 0 s { 100 sub add } forall ==
