% concat makes a new array; the originals are unchanged
/a [1 2] def /b [3] def a b concat dup == 0 9 put a == [] [] concat ==
% expect: [1 2 3]
% expect: [1 2]
% expect: []
