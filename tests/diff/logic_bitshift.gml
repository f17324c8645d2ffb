% bitshift left with a positive count, right with a negative one
1 0 bitshift == 1 1 bitshift == 1 4 bitshift == 1 30 bitshift == 3 10 bitshift ==
1024 -1 bitshift == 1024 -10 bitshift == 1024 -11 bitshift == 7 -1 bitshift == 7 -3 bitshift ==
255 -4 bitshift == 255 4 bitshift == 0 5 bitshift == 0 -5 bitshift ==
5 2 bitshift -2 bitshift ==
1 10 bitshift 1 -10 bitshift ==
1 20 bitshift type ==
[ 0 1 2 3 4 5 6 7 8 ] { 1 exch bitshift } forall pstack clear
% negative integers shift right arithmetically in Ghostscript
-8 -1 bitshift == -1 -1 bitshift == -1024 -3 bitshift == -1 1 bitshift == -5 2 bitshift ==
1 40 bitshift == 1 40 bitshift -40 bitshift ==
