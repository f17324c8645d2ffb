% array get put length
3 array == 0 array == 0 array length ==
/a 4 array def a 0 10 put a 3 "x" put a == a length ==
a 0 get == a 1 get == a 3 get ==
[1 2 3] 1 get == [[1 2] [3 4]] 1 get 0 get ==
/b [5 6 7] def b 2 b 0 get put b ==
b dup 0 exch 1 get put b ==
{1 2 3} 1 get == {1 /x 2} 1 get == {1 /x 2} 1 get xcheck = {1 {2} 3} 1 get xcheck =
/c 3 array def 0 1 2 { c exch dup dup mul put } for c ==
[ 1 2.5 "s" ] { } forall pstack clear
% arrays are shared by reference
/d [1 2 3] def /e d def e 0 100 put d ==
% nested
/m [ [0 0] [0 0] ] def m 1 get 0 7 put m ==
"abc" 1 get == "abc" 0 get type ==
/s 3 string def s 0 65 put s 1 66 put s 2 67 put s == s =
/t "hello" def t 0 72 put t ==
