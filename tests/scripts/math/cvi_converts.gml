% cvi truncates reals and reads strings as numbers
3.9 cvi = -3.9 cvi = "42" cvi = " 17 " cvi = "2.5" cvi = 7 cvi = 3.9 cvi type =
% expect: 3
% expect: -3
% expect: 42
% expect: 17
% expect: 2
% expect: 7
% expect: integertype
