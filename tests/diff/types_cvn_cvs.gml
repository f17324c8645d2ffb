% cvn cvs
"abc" cvn == "abc" cvn type == "abc" cvn /abc eq = "" cvn length ==
"x y" cvn length == "abc" cvx cvn xcheck = "abc" cvn xcheck =
/q 5 def "q" cvn load == "q" cvx cvn exec ==
/s 20 string def
42 s cvs == -17 s cvs == 0 s cvs == 2.5 s cvs == -0.25 s cvs == 3.0 s cvs ==
true s cvs == false s cvs == /name s cvs == "str" s cvs == /add load s cvs ==
[1] s cvs == null s cvs == << >> s cvs == {1} s cvs ==
123456 s cvs length == 1000000 s cvs ==
% cvs returns a substring sharing s
/s2 10 string def /r 99 s2 cvs def r == s2 0 2 getinterval == r length ==
s2 0 get == s2 2 get ==
% the rest of the string is untouched
/s3 "abcdefgh" def 12 s3 cvs == s3 ==
% cvs into a string that is too small
{ 12345 3 string cvs } stopped pstack clear
$error /errorname get ==
/longname s cvs cvn /longname eq =
