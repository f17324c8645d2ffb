% get on a string gives the character code
"ABC" 0 get = "ABC" 2 get =
% expect: 65
% expect: 67
