% forall over a getinterval sees only the interval
[10 20 30 40 50] 1 3 getinterval {=} forall "xyz" 1 1 getinterval {=} forall
% expect: 20
% expect: 30
% expect: 40
% expect: 121
