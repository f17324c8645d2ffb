% dot needs vectors of the same size
(1,2) (1,2,3) dot
% expect error: typecheck in 'dot'
