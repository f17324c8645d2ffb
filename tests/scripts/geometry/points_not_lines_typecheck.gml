% ballsholding takes points, not zero-length lines.
[ [(0,0,0) 1] ] balls [ [(0,0,0) (0,0,0)] ] lines ballsholding
% expect error: typecheck in 'ballsholding'
% expect stderr: operand 2 must be points, got lines
