% the absolute value of -2^63 does not fit: it is the real 2^63
-9223372036854775808 abs dup type = 9223372036854775808.0 eq =
% expect: realtype
% expect: true
