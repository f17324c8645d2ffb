% count words with a dictionary, then report them in a fixed order
/words ["the" "cat" "and" "the" "hat" "and" "the" "end"] def
/counts 10 dict def
words { dup cvn counts exch known { cvn counts exch 2 copy get 1 add put } { cvn counts exch 1 put } ifelse } forall
counts length =
["the" "cat" "and" "hat" "end"] { dup print ": " print cvn counts exch get = } forall
% expect: 5
% expect: the: 3
% expect: cat: 1
% expect: and: 2
% expect: hat: 1
% expect: end: 1
