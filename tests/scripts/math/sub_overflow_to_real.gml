% -2^63 - 1 does not fit in 64 bits: it becomes a real
-9223372036854775808 1 sub type =
-9223372036854775807 1 sub dup type = =
% expect: realtype
% expect: integertype
% expect: -9223372036854775808
