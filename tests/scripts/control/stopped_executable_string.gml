% stopped runs an executable string; an error inside it is caught
"1 0 div" cvx stopped = pstack clear "2 3 add" cvx stopped = =
% expect: true
% expect: 0
% expect: 1
% expect: false
% expect: 5
