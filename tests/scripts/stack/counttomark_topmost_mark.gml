% with several marks, counttomark stops at the topmost one
mark 1 mark 2 3 4 counttomark =
% expect: 3
