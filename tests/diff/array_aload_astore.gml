% aload astore
[1 2 3] aload pstack clear
[ ] aload pstack clear
{ 1 add } aload pstack clear
1 2 3 3 array astore == 
"a" /b 2 array astore ==
0 array astore ==
10 20 30 40 2 array astore pstack clear
[1 2 3] aload pop add add ==
/a 3 array def 7 8 9 a astore pop a ==
[ [1 2] [3 4] ] aload pop aload pop exch 3 -1 roll aload pop pstack clear
% astore into an interval
/b [0 0 0 0 0] def 5 6 b 1 2 getinterval astore pop b ==
/s [1 2 3] def s aload s eq = pop pop pop
