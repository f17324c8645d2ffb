% 0 0 atan has no angle
0 0 atan
% expect error: undefinedresult in 'atan'
