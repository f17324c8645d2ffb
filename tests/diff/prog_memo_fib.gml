% Fibonacci memoised in a dictionary
/memo 100 dict def
memo 0 0 put memo 1 1 put
/mfib { % n -> fib(n)
  memo 1 index known { memo exch get } {
    dup dup 1 sub mfib exch 2 sub mfib add
    memo 2 index 2 index put exch pop
  } ifelse } def
50 mfib ==
80 mfib ==
[ 0 1 15 { mfib } for ] ==
memo length ==
% the memo table holds each value once: its sum is fib(82) - 1
0 memo { exch pop add } forall == 82 mfib 1 sub ==
