% rrand reads back the state that srand set and rand advanced
42 srand rrand = rand pop rrand = 100 srand rand =
% expect: 42
% expect: 705894
% expect: 1680700
