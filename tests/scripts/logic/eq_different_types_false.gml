% values of different types are not equal (no error)
1 "1" eq = null false eq = true true eq = null null eq = /a 1 eq =
% expect: false
% expect: false
% expect: true
% expect: true
% expect: false
