% print takes a string only
42 print
% expect error: typecheck in 'print'
