% a second def replaces the value
/x 1 def /x 2 def x = currentdict length 0 gt =
% expect: 2
% expect: true
