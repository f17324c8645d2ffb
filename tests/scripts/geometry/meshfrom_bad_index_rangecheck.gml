% A face that names a missing vertex is refused.
[ (0,0,0) (1,0,0) (0,1,0) ] [ [0 1 3] ] meshfrom
% expect error: rangecheck in 'meshfrom'
