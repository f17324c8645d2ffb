% what an error leaves on the operand stack: the operands as they were before the operator
1 "a" { add } stopped pstack clear
1 2 { "x" add } stopped pstack clear
{ 1 2 3 "x" mul } stopped pstack clear
[1 2 3] 5 { get } stopped pstack clear
{ [1 2 3] 5 get } stopped pstack clear
{ 10 0 idiv } stopped pstack clear
{ 10 0 div } stopped pstack clear
7 { 1 0 div } stopped pstack clear
{ 1 2 nosuch 3 } stopped pstack clear
{ -4 sqrt } stopped pstack clear
{ mark 1 2 3 ] pop ] } stopped pstack clear
{ 5 exch } stopped pstack clear
{ 1 2 3 { stop } repeat } stopped pstack clear
% the loop state is gone after an error, but the stack keeps what the loop pushed
{ 0 1 5 { dup 3 eq { "x" add } if } for } stopped pstack clear
{ [1 2 3] { dup 2 eq { pop /oops cvx exec } if } forall } stopped pstack clear
% stopped inside stopped: the inner one catches
{ { 1 "a" add } stopped "inner" exch } stopped pstack clear
% errorname is refreshed by each error
{ 1 0 idiv } stopped pop clear $error /errorname get ==
{ pop } stopped pop $error /errorname get ==
{ foo } stopped pop $error /errorname get ==
{ [ ] 0 get } stopped pop clear $error /errorname get ==
{ counttomark } stopped pop $error /errorname get ==
clear
% an error inside a procedure called from a procedure
/inner { 1 0 idiv } def /outer { 5 inner 6 } def
{ outer } stopped pstack clear
% recover and go on after each of several errors
[ { 1 0 idiv } { pop } { 2 3 } { nosuch } { 4 } { 5 { 6 } } ] { stopped pstack clear } forall
% a count of the errors, carried across them in a dictionary
/errs 0 def [ { 1 0 idiv } { 2 } { nosuch } { 3 4 add } { [ 1 ] 1 get } ] { stopped { /errs errs 1 add def } if clear } forall errs ==
