% stop and stopped
{ 1 2 3 } stopped == pstack clear
{ stop } stopped ==
{ 1 2 stop 3 } stopped pstack clear
{ { stop } stopped "inner" = = stop } stopped "outer" = =
{ "before" = stop "after" = } stopped =
5 { stop } stopped pop ==
{ 1 { stop } repeat } stopped =
{ 0 1 10 { dup 5 eq { stop } if } for } stopped pstack clear
{ { 1 } loop } pop "not run" =
{ [ 1 2 3 { stop } ] } stopped pstack clear
/f { g } def /g { stop } def { f } stopped =
3 stopped pstack clear
"s" stopped pstack clear
/q { stop } def /q cvx stopped =
{ true } stopped pstack clear
% stop inside a loop inside stopped ends both
/n 0 def { { /n n 1 add def n 4 eq { stop } if } loop } stopped n pstack clear
