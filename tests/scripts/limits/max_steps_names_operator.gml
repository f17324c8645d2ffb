% --max-steps met inside an operator's own work names that operator: unionvolume's kernel
% meters its ray-prism intervals, so the limit falls within the call
% args: --max-steps 100000
usereg [ [(0,0,0) (0,1000000,0)] ] lines !l
{ :l 8.5 8 unionvolume pop } loop
% expect error: limitcheck in 'unionvolume'
% expect stderr: --max-steps=100000
