% recursive Fibonacci, bound
/fib { dup 2 lt { } { dup 1 sub fib exch 2 sub fib add } ifelse } bind def
0 1 20 { fib = } for
25 fib ==
% iterative, for comparison
/fibi { 0 1 3 -1 roll { exch 1 index add } repeat pop } bind def
[ 0 1 30 { fibi } for ] ==
30 fibi 30 fib eq =
