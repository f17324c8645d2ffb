% pop removes only the top value
1 2 3 pop pstack
% expect: 2
% expect: 1
