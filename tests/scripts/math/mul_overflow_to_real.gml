% 2^62 * 2 overflows 64-bit integers: the product is the real 2^63
4611686018427387904 2 mul dup type = 9223372036854775808.0 eq =
3037000499 3037000499 mul dup type = =
% expect: realtype
% expect: true
% expect: integertype
% expect: 9223372030926249001
