% right after a caught stack overflow the stack is full again (the operands are kept, with
% stopped's true on top): further pushes must overflow again, not write past the limit.
% (Ghostscript instead moves the stack into $error /ostack and clears it.)
{ {1} loop } stopped
0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
count "never printed" =
% expect error: stackoverflow
