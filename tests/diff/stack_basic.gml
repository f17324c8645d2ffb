% pop exch dup clear count on every kind of value
count =
1 2 3 pop pstack count = clear
1 2 exch pstack clear
"a" /b exch pstack clear
3.5 dup pstack clear
[1 2] dup 0 99 put pstack clear      % dup shares the array
"xy" dup == ==
true false exch = =
null dup pstack clear
1 2 3 4 5 count = clear count =
1 2 3 clear pstack count =
mark 1 2 count = clear
1 dup dup dup add add add =
/x 7 exch pop =
1 2 3 exch pop exch pop =
{1 2} dup exch pop ==
0 10 { dup } repeat count = clear
"done" =
