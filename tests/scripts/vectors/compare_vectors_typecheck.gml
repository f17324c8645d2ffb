% vectors have no order: lt is a typecheck
(1,2) (1,2) lt
% expect error: typecheck in 'lt'
