% there is no vector / vector
(1,2,3) (1,2,3) div
% expect error: typecheck in 'div'
