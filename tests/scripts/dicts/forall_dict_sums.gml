% forall over a dictionary visits every entry once
/d << /a 1 /b 10 /c 100 >> def 0 d {exch pop add} forall = 0 d {pop pop 1 add} forall =
% expect: 111
% expect: 3
