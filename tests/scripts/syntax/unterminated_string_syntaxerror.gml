% a string with no closing quote
1 2 "abc
% expect error: syntaxerror
% expect stderr: unterminated string
