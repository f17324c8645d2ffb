% an integer and a real add to a real, even when the result is integral
2 3.5 add = 2 3.0 add dup = type =
% expect: 5.5
% expect: 5.0
% expect: realtype
