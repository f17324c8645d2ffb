% clip turns rays into the segments inside the box.
[ (0,0,-5) (0,0,1) ray  (5,5,5) (1,0,0) ray ] (-1,-1,-1) (1,1,1) clip dup == segments ==
% expect: -lines:1-
% expect: [[(0,0,-1) (0,0,1)]]
