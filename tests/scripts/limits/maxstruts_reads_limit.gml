% maxstruts gives the --max-struts limit that clip enforces (the default, then as set).
maxstruts ==
% expect: 2000000
