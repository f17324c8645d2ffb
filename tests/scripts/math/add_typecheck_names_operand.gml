% add of a number and a string: typecheck, naming the bad operand
1 "a" add
% expect error: typecheck in 'add'
% expect stderr: operand 2 must be a number or vector, got string
