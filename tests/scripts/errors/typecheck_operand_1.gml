% the report names which operand was wrong
"a" 1 add
% expect error: typecheck in 'add'
% expect stderr: operand 1 must be a number or vector, got string
