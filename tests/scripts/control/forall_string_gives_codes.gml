% forall over a string pushes each character code
"abc" {=} forall
% expect: 97
% expect: 98
% expect: 99
