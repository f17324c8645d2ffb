% cvlit of an operator keeps its type but makes it literal
/add load cvlit type = /add load cvlit xcheck = "abc" cvx length =
% expect: operatortype
% expect: false
% expect: 3
