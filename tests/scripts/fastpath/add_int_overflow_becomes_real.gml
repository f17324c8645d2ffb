% add, sub and mul of integers that overflow give reals, inside a bound procedure too
/f { 9223372036854775807 1 add = -9223372036854775807 10 sub = 4611686018427387904 4 mul = } bind def f
% expect: 9.22337203685e+18
% expect: -9.22337203685e+18
% expect: 1.84467440737e+19
