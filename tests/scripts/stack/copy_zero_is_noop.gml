% 0 copy copies nothing
1 2 0 copy count =
% expect: 2
