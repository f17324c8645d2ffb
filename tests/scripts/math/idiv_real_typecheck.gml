% idiv takes integers only
7.0 2 idiv
% expect error: typecheck in 'idiv'
