% pstack prints the whole stack with ==, top first, and leaves it
1 "two" /three pstack count =
% expect: /three
% expect: "two"
% expect: 1
% expect: 3
