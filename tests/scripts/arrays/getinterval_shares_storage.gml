% getinterval shares storage with the original: a put through it shows in both
/a [1 2 3 4] def a 1 2 getinterval dup 0 99 put == a ==
a 2 2 getinterval 0 get =
% expect: [99 3]
% expect: [1 99 3 4]
% expect: 3
