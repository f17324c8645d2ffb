% integer division by zero
5 0 idiv
% expect error: undefinedresult in 'idiv'
