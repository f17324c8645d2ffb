% logical and, or, xor of booleans
true false and = true true and = true false or = false false or = true false xor = true true xor =
% expect: false
% expect: true
% expect: true
% expect: false
% expect: true
% expect: false
