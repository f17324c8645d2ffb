% a zero vector has no direction
(0,0,0) normalize
% expect error: undefinedresult in 'normalize'
