% concat of two procedures is a procedure that runs both
{1 2} {add} concat dup == exec =
% expect: {1 2 add}
% expect: 3
