% cvr gives a real from a number or a numeric string
3 cvr = "1.5e2" cvr = 2 cvr type = "-7" cvr =
% expect: 3.0
% expect: 150.0
% expect: realtype
% expect: -7.0
