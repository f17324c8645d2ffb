% exec runs a procedure
{1 2 add} exec =
% expect: 3
