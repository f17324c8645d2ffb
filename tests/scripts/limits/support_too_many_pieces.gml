% support cuts each segment into pieces of reach/8; a reach so small that a segment would be
% over 1e9 pieces is refused (before, the count overflowed an int: undefined behaviour)
[ [ (0,0,0) (0,0,30) ] ] lines 5 16 prism
[ [ (-10,0,0) (10,0,0) ] ] lines exch 1e-300 support
% expect error: rangecheck
% expect stderr: over the limit of 1e9
