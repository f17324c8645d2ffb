% getinterval shares storage, putinterval copies into place
/a [1 2 3 4 5 6] def
a 1 3 getinterval == a 0 0 getinterval == a 0 6 getinterval == a 6 0 getinterval ==
/sub a 2 2 getinterval def sub 0 99 put a ==
sub 1 get == sub length ==
a 1 [ 7 8 ] putinterval a ==
a 0 [ ] putinterval a ==
a 4 [ 0 0 ] putinterval a ==
/s "abcdef" def
s 1 3 getinterval == s 0 0 getinterval == s 6 0 getinterval == s 2 4 getinterval ==
/ss s 1 2 getinterval def ss 0 88 put s ==
s 0 "XYZ" putinterval s ==
s 3 "" putinterval s ==
s 4 "12" putinterval s ==
/t 10 string def t 0 "hello" putinterval t 5 "world" putinterval t ==
% getinterval of a getinterval
/b [ 0 1 2 3 4 5 6 7 8 9 ] def b 2 6 getinterval 1 3 getinterval dup == 0 -1 put b ==
% putinterval into a shared interval updates the original
b 5 5 getinterval 1 [ 40 41 ] putinterval b ==
% procedures too
{ 1 2 3 4 } 1 2 getinterval ==
{ 1 2 3 4 } 1 2 getinterval xcheck =
