% stopped of a literal just pushes it and false
5 stopped = =
% expect: false
% expect: 5
