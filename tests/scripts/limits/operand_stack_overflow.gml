% pushing without end fills the operand stack: stackoverflow, with the stack intact
{ 1 } loop
% expect error: stackoverflow
