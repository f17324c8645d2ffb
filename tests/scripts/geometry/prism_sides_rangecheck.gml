% Prisms have 3 to 64 sides.
[ [(0,0,0) (0,0,10)] ] lines 1 2 prism
% expect error: rangecheck in 'prism'
% expect stderr: sides must be 3 to 64
