% word counting with a dictionary: split a text on spaces, count each word
/text "the quick brown fox jumps over the lazy dog the fox and the dog sleep" def
/counts 50 dict def
/addword { % string ->
  dup length 0 gt {
    cvn dup counts exch known { counts exch 2 copy get 1 add put } { counts exch 1 put } ifelse
  } { pop } ifelse } def
/start 0 def
0 1 text length 1 sub { /i exch def
  text i get 32 eq { text start i start sub getinterval addword /start i 1 add def } if } for
text start text length start sub getinterval addword
% order-free results
counts length ==
0 counts { exch pop add } forall ==
counts /the get == counts /fox get == counts /dog get == counts /quick get ==
counts /cat known =
% the most frequent count, and how many words appear exactly once
0 counts { exch pop 2 copy lt { exch } if pop } forall ==
0 counts { exch pop 1 eq { 1 add } if } forall ==
% total letters over distinct words
0 counts { pop length add } forall ==
