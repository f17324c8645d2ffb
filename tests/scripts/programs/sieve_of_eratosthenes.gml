% the primes below 60 with a sieve over a boolean array
/n 60 def
/sieve n array def
0 1 n 1 sub { sieve exch true put } for
sieve 0 false put sieve 1 false put
2 1 n 1 sub {
  /i exch def
  sieve i get { i i mul i n 1 sub { sieve exch false put } for } if
} for
[ 0 1 n 1 sub { dup sieve exch get not { pop } if } for ] ==
% expect: [2 3 5 7 11 13 17 19 23 29 31 37 41 43 47 53 59]
