% fib.gml: recursive Fibonacci with bind.
/fib { dup 2 lt {} { dup 1 sub fib exch 2 sub fib add } ifelse } bind def
35 fib =
