% division by zero
10 0 div
% expect error: undefinedresult in 'div'
% expect stderr: division by zero
