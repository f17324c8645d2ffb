% .a replaces the dictionary on the stack by its entry a
<< /a 7 /b 8 >> .a = count =
% expect: 7
% expect: 0
