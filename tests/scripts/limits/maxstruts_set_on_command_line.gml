% args: --max-struts 1234
maxstruts ==
% expect: 1234
