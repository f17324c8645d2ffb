% cleartomark pops down to and including the topmost mark
1 mark 2 mark 3 4 cleartomark pstack
% expect: 2
% expect: -mark-
% expect: 1
