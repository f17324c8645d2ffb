% bitshift takes integers only
1.0 2 bitshift
% expect error: typecheck in 'bitshift'
