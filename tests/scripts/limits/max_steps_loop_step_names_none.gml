% --max-steps met at a step of the loop's own names no operator, not the one that ran last
% (abs goes through the table, so it is the last operator called before each step)
% args: --max-steps 100000
{ -1 abs pop } loop
% expect error: limitcheck
% expect stderr: limitcheck: the script ran more than --max-steps=100000 steps
