% stop inside a loop inside stopped ends both
{ 0 { 1 add dup 3 eq {stop} if } loop } stopped = =
% expect: true
% expect: 3
