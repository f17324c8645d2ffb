% a ) on its own
1 )
% expect error: syntaxerror
% expect stderr: double quotes
