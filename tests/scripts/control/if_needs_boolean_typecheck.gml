% the condition of if must be a boolean
1 {2} if
% expect error: typecheck in 'if'
