% n index copies the value n below the top; 0 index is dup
10 20 30 0 index = 2 index = count =
% expect: 30
% expect: 10
% expect: 3
