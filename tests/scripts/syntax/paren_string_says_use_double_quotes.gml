% (…) is for vectors only: PostScript's (text) strings are a syntax error pointing to "…"
(hello) print
% expect error: syntaxerror
% expect stderr: double quotes
