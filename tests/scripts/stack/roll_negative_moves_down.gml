% a b c 3 -1 roll gives b c a
/a /b /c 3 -1 roll pstack
% expect: /a
% expect: /c
% expect: /b
