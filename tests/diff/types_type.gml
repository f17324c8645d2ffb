% type names of every core value
1 type == 1.5 type == true type == "s" type == /n type == [1] type == {1} type ==
null type == mark type == 1 dict type == << >> type == /add load type ==
/n cvx type == 3 array type == 3 string type == false type ==
1 type type == 1 type xcheck ==
% type gives an executable name: exec it through a dictionary of handlers
/integertype { "int" } def /realtype { "real" } def /stringtype { "string" } def
/arraytype { "array" } def /nametype { "name" } def /booleantype { "bool" } def
[ 1 2.5 "s" [0] /x true ] { type exec = } forall
