% a vector component that overflows is undefinedresult, as for numbers
(1e308,0,0) 10 mul
% expect error: undefinedresult in 'mul'
