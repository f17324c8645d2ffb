% clear removes everything, marks included
1 mark "x" clear count =
% expect: 0
