% getinterval gives count elements from index
[1 2 3 4 5] 1 3 getinterval == [1 2 3] 3 0 getinterval == [1 2 3] 0 3 getinterval ==
% expect: [2 3 4]
% expect: []
% expect: [1 2 3]
