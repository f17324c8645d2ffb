% only \n \t \" \\ (and a few more) are escapes in strings
"a\qb"
% expect error: syntaxerror
% expect stderr: unknown escape
