% a } with no {
1 2 }
% expect error: syntaxerror
% expect stderr: unmatched '}'
