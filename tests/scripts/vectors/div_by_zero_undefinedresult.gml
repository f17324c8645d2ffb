% dividing a vector by zero
(1,2,3) 0 div
% expect error: undefinedresult in 'div'
