% a vector has at most 3 components
(1,2,3,4)
% expect error: syntaxerror
% expect stderr: 2 or 3 components
