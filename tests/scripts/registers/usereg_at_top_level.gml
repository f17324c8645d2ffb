% usereg also works at the top level of a script
usereg 5 !x :x :x add =
% expect: 10
