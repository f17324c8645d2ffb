% if runs the procedure only when the condition is true
true {"ran" =} if false {"not" =} if 2 1 gt {"gt" =} if
% expect: ran
% expect: gt
