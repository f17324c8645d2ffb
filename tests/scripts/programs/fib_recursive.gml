% naive doubly recursive Fibonacci
/fib { dup 2 lt {} { dup 1 sub fib exch 2 sub fib add } ifelse } def
1 fib = 2 fib = 10 fib = 20 fib =
% expect: 1
% expect: 1
% expect: 55
% expect: 6765
