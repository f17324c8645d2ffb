% the length of an interval is its count
[1 2 3 4 5] 1 3 getinterval length = [1 2 3 4 5] 5 0 getinterval length =
% expect: 3
% expect: 0
