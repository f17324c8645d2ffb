0 1 1 10 { add } for ==
1.0 0.5 3.0 { pop } for
5 { 1 } repeat count { pop } repeat
0 { 1 add dup 100 gt { exit } if } loop
[1 2 3] { 2 mul } forall
<< /a 1 /b 2 >> { pop pop } forall
"abc" { pop } forall
{ 1 0 idiv } stopped { $error /errorname get == } if
{ stop } stopped pop
true { 1 } { 2 } ifelse false { 3 } if
/fact { dup 1 le { pop 1 } { dup 1 sub fact mul } ifelse } def 20 fact ==
/inf { inf } def { inf } stopped pop
