% --max-steps stops a runaway loop with limitcheck
% args: --max-steps 1000
{} loop
% expect error: limitcheck
% expect stderr: max-steps
