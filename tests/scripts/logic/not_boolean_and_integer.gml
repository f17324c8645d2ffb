% not is logical on booleans and the bitwise complement on integers
true not = false not = 5 not = 0 not = -1 not =
% expect: false
% expect: true
% expect: -6
% expect: -1
% expect: 0
