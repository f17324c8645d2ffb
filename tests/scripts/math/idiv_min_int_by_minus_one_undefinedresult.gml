% -2^63 -1 idiv has no integer result: Ghostscript reports undefinedresult (idiv always gives an integer)
-9223372036854775808 -1 idiv
% expect error: undefinedresult in 'idiv'
