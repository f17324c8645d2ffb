% add with a single operand; the report says how many were needed
"start" = 1 add
% expect: start
% expect error: stackunderflow in 'add'
% expect stderr: needs 2 operands
