% putinterval copies an array into another from an index
/a [1 2 3 4 5] def a 1 [8 9] putinterval a == a 3 [] putinterval a ==
% expect: [1 8 9 4 5]
% expect: [1 8 9 4 5]
