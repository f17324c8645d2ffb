% type gives the type name of each core value
1 type = 1.0 type = true type = null type = mark type = /a type = "s" type =
[1] type = {1} type = 1 dict type = /add load type =
% expect: integertype
% expect: realtype
% expect: booleantype
% expect: nulltype
% expect: marktype
% expect: nametype
% expect: stringtype
% expect: arraytype
% expect: arraytype
% expect: dicttype
% expect: operatortype
