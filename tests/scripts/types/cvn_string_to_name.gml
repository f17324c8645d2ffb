% cvn makes a name from a string; an executable string gives an executable name
"abc" cvn == "abc" cvn /abc eq = "abc" cvx cvn xcheck = "abc" cvn type =
% expect: /abc
% expect: true
% expect: true
% expect: nametype
