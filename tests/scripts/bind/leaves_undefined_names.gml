% names that are not defined are left alone
{nosuch 1} bind ==
% expect: {nosuch 1}
