% a vector operand is named by its type word
(1,2,3) 1 idiv
% expect error: typecheck in 'idiv'
% expect stderr: got vec3
