% the sieve of Eratosthenes up to 200
/n 200 def
/flags n 1 add array def
0 1 n { flags exch true put } for
flags 0 false put flags 1 false put
2 1 n sqrt cvi {
  /i exch def
  flags i get { i i mul i n { flags exch false put } for } if
} for
[ 0 1 n { dup flags exch get not { pop } if } for ] dup length == ==
% count primes below 10000 with a string as the bit set
/m 10000 def /bits m string def
2 1 m 1 sub { /i exch def bits i get 0 eq { i i mul i m 1 sub { bits exch 1 put } for } if } for
0 2 1 m 1 sub { bits exch get 0 eq { 1 add } if } for ==
