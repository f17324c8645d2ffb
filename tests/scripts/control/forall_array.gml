% forall pushes each element of an array
[1 "two" /three] {==} forall
% expect: 1
% expect: "two"
% expect: /three
