% strings: construction, get put, comparison, interval and conversion
/s 5 string def s length == s 0 get == s == 
"hello" length == "hello" 1 get ==
/t "hello" def t 0 104 put t 4 33 put t ==
"abc" "abc" eq = "abc" dup eq = "abc" "abcd" eq =
% a string literal in a procedure is the same object every time it runs
/f { "aaa" } def f 0 66 put f ==
% string comparison by bytes
/strs [ "b" "ab" "abc" "" "B" "ba" "a\0" "a" ] def
strs { /x exch def [ strs { x exch lt } forall ] == } forall
strs { /x exch def 0 strs { x exch ge { 1 add } if } forall } forall pstack clear
"abc" 1 1 getinterval "b" eq =
"ab\tc" == "ab\tc" length ==
"\\" length == "\"" length == "\"q\"" ==
"(paren)" == "(paren)" = "(" length == "a)" =
"%not a comment" = "%" length ==
"percent % inside" ==
% string as an array of codes
0 "AZaz09" { add } forall ==
[ "abc" { 1 add } forall ] ==
/u 3 string def 0 1 2 { u exch dup 97 add put } for u ==
