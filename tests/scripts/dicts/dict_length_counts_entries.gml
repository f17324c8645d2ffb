% length of a dictionary is its number of entries, not its capacity
10 dict length = << /a 1 >> length =
% expect: 0
% expect: 1
