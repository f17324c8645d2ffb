% dup copies the reference, not the array: a change through one copy shows in the other
[1 2 3] dup 0 99 put ==
% expect: [99 2 3]
