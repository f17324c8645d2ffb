% :x of a register never stored is undefined
{usereg :nothing} exec
% expect error: undefined
% expect stderr: ':nothing' is not set
