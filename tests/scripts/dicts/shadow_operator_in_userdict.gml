% an operator's name can be redefined in userdict; systemdict keeps the operator
/add {sub} def 5 3 add = 5 3 systemdict /add get exec =
% expect: 2
% expect: 8
