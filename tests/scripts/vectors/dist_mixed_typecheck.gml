% dist needs two vectors of one size
(0,0) (1,2,2) dist
% expect error: typecheck in 'dist'
