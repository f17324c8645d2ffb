% loop runs until exit
0 {1 add dup 5 ge {exit} if} loop =
% expect: 5
