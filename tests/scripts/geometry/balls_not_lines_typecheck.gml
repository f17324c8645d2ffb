% The dispatcher tells balls from struts: lines where balls are due is a typecheck, before
% the body runs (zero-length segments are struts, not balls).
[ [(0,0,0) (1,0,0)] ] lines [ [(0,0,0) (0,0,0) 1] ] lines 0.5 cutballs
% expect error: typecheck in 'cutballs'
% expect stderr: operand 2 must be balls, got lines
