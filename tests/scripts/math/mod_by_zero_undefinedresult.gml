% mod by zero
5 0 mod
% expect error: undefinedresult in 'mod'
