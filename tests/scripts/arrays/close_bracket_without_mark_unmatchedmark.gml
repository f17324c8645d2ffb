% ] with no mark on the stack
1 2 ]
% expect error: unmatchedmark in ']'
