% an infinite loop under --max-steps ends with limitcheck
% args: --max-steps 1000
{1 pop} loop
% expect error: limitcheck
% expect stderr: --max-steps=1000
