% copy of arrays, strings and dictionaries
/a [1 2 3] def /b 5 array def a b copy == b ==
/c [9 9 9] def [7 8] c copy == c ==
/e 3 array def a e copy pop e 0 100 put a == e ==
/s1 "abc" def /s2 "xxxxx" def s1 s2 copy == s2 ==
/s3 3 string def s1 s3 copy pop s3 0 65 put s1 == s3 ==
"" 3 string copy length ==
/d1 << /x 1 /y 2 >> def /d2 5 dict def d1 d2 copy pop
d2 /x get == d2 /y get == d2 length == d2 /x 10 put d1 /x get ==
/d3 << /z 3 >> def d1 d3 copy pop d3 length == d3 /z get == d3 /y get ==
% a copy into a shorter array fails with rangecheck
{ [1 2 3] 2 array copy } stopped pstack clear $error /errorname get ==
{ "abcd" 2 string copy } stopped pstack clear $error /errorname get ==
% copy of procedures keeps the destination's attributes
{ 1 2 } 2 array copy ==
[ 1 2 ] { 0 0 } copy ==
