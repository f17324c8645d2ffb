% exit leaves only the innermost loop
0 1 3 { /i exch def
  0 1 10 { /j exch def j i gt { exit } if i j add = } for
  "next" = } for
/c 0 def
{ { /c c 1 add def c 3 ge { exit } if } loop "inner done" = c 10 ge { exit } if /c c 5 add def } loop
c ==
3 { [ 1 2 3 ] { dup 2 eq { exit } if = } forall "x" = } repeat
{ 5 { 1 exit } repeat 2 exit 3 } loop pstack clear
1 1 3 { { dup = exit } loop } for
/found false def
0 1 9 { /a exch def 0 1 9 { /b exch def a b mul 42 eq { /found true def exit } if } for found { exit } if } for
a == b == found ==
% exit from inside stopped-free nested procedures
{ { { exit } exec } exec "not here" = } loop "out" =
