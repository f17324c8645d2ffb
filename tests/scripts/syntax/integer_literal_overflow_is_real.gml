% an integer literal too large for 64 bits reads as a real
9223372036854775807 type = 9223372036854775808 type = -9223372036854775808 type = -9223372036854775809 type =
% expect: integertype
% expect: realtype
% expect: integertype
% expect: realtype
