% lines packs point pairs; segments unpacks them; length counts them.
[ [(0,0,0) (1,0,0)] [(0,1,0) (0,2,0)] ] lines dup length == segments 1 get ==
% expect: 2
% expect: [(0,1,0) (0,2,0)]
