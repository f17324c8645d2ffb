% exch swaps the two topmost values and leaves the rest
0 1 2 exch pstack
% expect: 1
% expect: 2
% expect: 0
