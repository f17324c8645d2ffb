% ceiling rounds up; an integer stays an integer, a real stays real
3.2 ceiling = -3.2 ceiling = 4 ceiling dup = type = 3.2 ceiling type =
% expect: 4.0
% expect: -3.0
% expect: 4
% expect: integertype
% expect: realtype
