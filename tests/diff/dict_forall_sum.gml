% forall over dictionaries: order differs between implementations, so only sums and counts
/d 20 dict def
1 1 20 { dup dup mul d 3 1 roll put } for
d length ==
0 d { pop add } forall ==
0 d { exch pop add } forall ==
0 d { mul add } forall ==
/count2 0 def d { pop 2 mod 0 eq { /count2 count2 1 add def } if } forall count2 ==
% deleting keys while iterating over a copy
/e d length dict def d e copy pop
e { pop dup 5 gt { e exch undef } { pop } ifelse } forall
e length == 0 e { add add } forall ==
% a dictionary of string lengths
/w << /apple 5 /kiwi 4 /banana 6 >> def
0 w { exch length eq { 1 add } if } forall ==
