% a procedure is an executable array: get, length and forall work on it
{10 20 30} dup length = dup 1 get = {=} forall
% expect: 3
% expect: 20
% expect: 10
% expect: 20
% expect: 30
