% code before a syntax error has run; nothing after it does
"before" = ) "after" =
% expect: before
% expect error: syntaxerror
