% a path through a value that is not a dictionary
<< /a << /b 1 >> >> .a.b.c
% expect error: typecheck
