% .a.b looks up a in the dictionary on the stack, then b in that
<< /a << /b 42 /c << /d "deep" >> >> >> dup .a.b = .a.c.d =
% expect: 42
% expect: deep
