% get reads an element by index
[10 20 30] 0 get = [10 20 30] 2 get = [[1 2] 3] 0 get ==
% expect: 10
% expect: 30
% expect: [1 2]
