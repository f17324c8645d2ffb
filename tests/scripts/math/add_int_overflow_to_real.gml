% integers are 64-bit; a sum past the range becomes a real (as PostScript does)
9223372036854775807 dup = 1 add dup type = 9.223372036854775807e18 eq =
2147483647 1 add dup = type =
% expect: 9223372036854775807
% expect: realtype
% expect: true
% expect: 2147483648
% expect: integertype
