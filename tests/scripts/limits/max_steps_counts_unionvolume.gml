% unionvolume charges a step per 64 ray-prism intervals it computes (up to ~0.3 s a call): a
% loop of it ran minutes within 100 000 steps (found by fuzz_eval)
% args: --max-steps 100000
usereg [ [(0,0,0) (0,1000000,0)] ] lines !l
{ :l 8.5 8 unionvolume pop } loop
% expect error: limitcheck
% expect stderr: --max-steps=100000
