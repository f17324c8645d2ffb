% print writes a string without a newline
"a" print "b" print "c" = "" print "d" =
% expect: abc
% expect: d
