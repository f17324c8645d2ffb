% repeat loop exit
3 { "hi" = } repeat
0 { "never" = } repeat
0 10 { 1 add } repeat ==
1 10 { 2 mul } repeat ==
/i 0 def { i 5 ge { exit } if i = /i i 1 add def } loop
/n 0 def { /n n 1 add def n 100 eq { exit } if } loop n ==
5 { exit "never" = } repeat "after" =
0 10 { dup 3 eq { exit } if 1 add } repeat ==
0 1 10 { dup 4 gt { exit } if = } for
[ 1 2 3 4 5 ] { dup 3 eq { pop exit } if = } forall
"abc" { dup 98 eq { pop exit } if = } forall
1 { 2 { "in" = } repeat "out" = } repeat
0 3 { 3 { 1 add } repeat } repeat ==
count ==
