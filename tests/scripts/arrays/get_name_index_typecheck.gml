% an array index must be an integer
[1 2] /a get
% expect error: typecheck in 'get'
