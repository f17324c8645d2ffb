% sieve.gml: primes below 300000 by the sieve of Eratosthenes, 15 times over one array.
/n 300000 def /a n 1 add array def
15 {
  0 1 n { a exch true put } for
  2 1 n { dup a exch get { dup dup mul n le { dup dup mul exch n { a exch false put } for } { pop } ifelse } { pop } ifelse } for
} repeat
0 2 1 n { a exch get { 1 add } if } for =
