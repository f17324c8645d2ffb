% put stores into an array in place
/a [1 2 3] def a 1 "two" put a == a 0 [0] put a ==
% expect: [1 "two" 3]
% expect: [[0] "two" 3]
