% a % starts a comment that runs to the end of the line
1 % 2 3 add =
2 add = % more comment
"a%b" = % a % inside a string is text
% expect: 3
% expect: a%b
