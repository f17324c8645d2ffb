% a vector needs 2 or 3 components: (5) is not one
(5)
% expect error: syntaxerror
% expect stderr: double quotes
