% >> with no <<
/a 1 >>
% expect error: unmatchedmark in '>>'
