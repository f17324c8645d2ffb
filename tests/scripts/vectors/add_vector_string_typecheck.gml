% a vector and a string do not add
(1,2,3) "x" add
% expect error: typecheck in 'add'
% expect stderr: operand 2 must be a number or vector, got string
