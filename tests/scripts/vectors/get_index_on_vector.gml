% get with an index reads a vector component
(4,5,6) 0 get = (4,5,6) 2 get = (4,5) 1 get =
% expect: 4.0
% expect: 6.0
% expect: 5.0
