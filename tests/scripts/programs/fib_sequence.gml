% Fibonacci numbers 0..12 with a recursive definition, printed on one line
/fib { dup 2 lt {} { dup 1 sub fib exch 2 sub fib add } ifelse } def
0 1 12 { fib 10 string cvs print " " print } for "" =
25 fib =
% expect: 0 1 1 2 3 5 8 13 21 34 55 89 144
% expect: 75025
