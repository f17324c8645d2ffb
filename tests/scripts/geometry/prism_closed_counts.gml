% prism makes one closed n-sided prism per segment: 4n-4 triangles.
[ [(0,0,0) (0,0,10)] [(5,0,0) (5,10,0)] ] lines 1 8 prism dup length == meshinfo dup /closed get == /components get ==
% expect: 56
% expect: true
% expect: 2
