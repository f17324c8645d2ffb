% neg of -2^63 becomes a real
-9223372036854775808 neg type =
% expect: realtype
