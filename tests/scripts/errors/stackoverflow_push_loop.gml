% pushing forever fills the operand stack
{1} loop
% expect error: stackoverflow
% expect stderr: operand stack is full
