% the Ackermann function, for small arguments
/ack {
  1 index 0 eq { exch pop 1 add } {
    dup 0 eq { pop 1 sub 1 ack } {
      1 index exch 1 sub ack exch 1 sub exch ack
    } ifelse
  } ifelse
} def
0 0 ack = 1 2 ack = 2 3 ack = 3 3 ack =
% expect: 1
% expect: 4
% expect: 9
% expect: 61
