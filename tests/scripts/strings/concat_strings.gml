% concat joins two strings into a new one
/a "foo" def a "bar" concat dup = length = a = "" "" concat length =
% expect: foobar
% expect: 6
% expect: foo
% expect: 0
