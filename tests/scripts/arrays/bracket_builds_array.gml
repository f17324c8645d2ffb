% [ ... ] collects the values above the mark, evaluating what is inside
[1 2 add "s" [3] /n] == [] == [ 1 2 3 ] length =
% expect: [3 "s" [3] /n]
% expect: []
% expect: 3
