% forall over a dictionary pushes key and value
<< /only 42 >> {exch == ==} forall
0 << /a 1 /b 2 /c 3 >> {exch pop add} forall =
% expect: /only
% expect: 42
% expect: 6
