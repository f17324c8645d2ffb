% stack prints with =, top first, and leaves the stack
1 "two" /three [4] stack count =
% expect: --nostringval--
% expect: three
% expect: two
% expect: 1
% expect: 4
