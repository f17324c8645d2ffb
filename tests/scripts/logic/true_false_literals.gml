% true and false are operators pushing booleans
true = false = true type = /true load xcheck = true false ne =
% expect: true
% expect: false
% expect: booleantype
% expect: false
% expect: true
