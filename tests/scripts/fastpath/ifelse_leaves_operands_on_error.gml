% after a failed ifelse its operands are on the stack as before
{ /f { 0 {1} {2} ifelse } bind def f } stopped = count =
% expect: true
% expect: 3
