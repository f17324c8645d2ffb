% a fast-path operator with a wrong operand reports as the operator does
/f { 1 "x" add } bind def f
% expect error: typecheck
% expect stderr: typecheck in 'add': operand 2 must be a number or vector, got string
