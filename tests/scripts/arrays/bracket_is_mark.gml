% [ is a mark: counttomark and ] see it
[ 1 2 counttomark = ] == [ mark ] length = count =
% expect: 2
% expect: [1 2]
% expect: 0
% expect: 1
