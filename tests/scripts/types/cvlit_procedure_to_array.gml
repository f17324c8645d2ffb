% cvlit makes a procedure literal: it prints as an array and exec pushes it
{1 2} cvlit dup == xcheck = {3 4} cvlit exec ==
% expect: [1 2]
% expect: false
% expect: [3 4]
