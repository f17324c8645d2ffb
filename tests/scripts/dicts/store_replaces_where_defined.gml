% store replaces the binding where the name is found, not in the current dictionary
/x 1 def 5 dict begin /x 2 store x = currentdict /x known = end x =
% expect: 2
% expect: false
% expect: 2
