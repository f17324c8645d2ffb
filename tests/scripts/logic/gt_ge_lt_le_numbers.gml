% ordering of numbers, mixing integers and reals
2 1 gt = 1 1 gt = 1 1 ge = 1.5 1 ge = 1 2 lt = 2 2 lt = 2 2.0 le = 3 2 le =
% expect: true
% expect: false
% expect: true
% expect: true
% expect: true
% expect: false
% expect: true
% expect: false
