% copying between overlapping intervals of one array moves the values as Ghostscript does
/a [1 2 3 4] def a 0 3 getinterval a 1 3 getinterval copy pop a ==
/b [1 2 3 4] def b 1 b 0 3 getinterval putinterval b ==
/c [1 2 3 4] def c 0 c 1 3 getinterval putinterval c ==
% expect: [1 1 2 3]
% expect: [1 1 2 3]
% expect: [2 3 4 4]
