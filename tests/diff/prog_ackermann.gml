% Ackermann's function, recursive through the operand stack
/ack { % m n -> A(m,n)
  exch dup 0 eq
  { pop 1 add }
  { exch dup 0 eq
    { pop 1 sub 1 ack }
    { 1 index exch 1 sub ack exch 1 sub exch ack }
    ifelse }
  ifelse } def
0 0 ack == 1 2 ack == 2 3 ack == 3 3 ack ==
0 1 3 { /m exch def [ 0 1 3 { m exch ack } for ] == } for
