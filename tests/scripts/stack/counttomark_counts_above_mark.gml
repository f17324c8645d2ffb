% counttomark counts the values above the topmost mark and leaves them
1 mark 2 3 counttomark = count =
% expect: 2
% expect: 4
