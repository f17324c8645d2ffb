% bind charges a step per element it walks
% args: --max-steps 100000
100000 array cvx { dup bind pop } loop
% expect error: limitcheck
