% PostScript-style (string) is a syntax error that points to double quotes
(not a vector) =
% expect error: syntaxerror
% expect stderr: syntaxerror_paren_text.gml:2:1: syntaxerror
% expect stderr: double quotes
