% count pushes the depth, not counting itself
count = 1 2 count = clear [1 2 3] count =
% expect: 0
% expect: 2
% expect: 1
