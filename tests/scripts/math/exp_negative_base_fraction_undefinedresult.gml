% a negative base with a fractional exponent has no real result
-8 0.5 exp
% expect error: undefinedresult in 'exp'
