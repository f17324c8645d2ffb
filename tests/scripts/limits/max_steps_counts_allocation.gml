% allocation charges a step per 64 bytes it clears: a loop allocating 3.2 MB arrays reaches the
% step limit in a few turns (it took 4.7 s in 100 000 steps when allocation was one step)
% args: --max-steps 100000
{ 100000 array pop } loop
% expect error: limitcheck
% expect stderr: --max-steps=100000
