% Towers of Hanoi with 3 discs, recursive with registers; and the move count for 10 discs
/hanoi { % n from to via
  usereg !via !to !from !n
  :n 0 gt {
    :n 1 sub :from :via :to hanoi
    :from print "->" print :to =
    :n 1 sub :via :to :from hanoi
  } if
} def
3 "A" "C" "B" hanoi
/moves { dup 0 gt { 1 sub moves 2 mul 1 add } { pop 0 } ifelse } def
10 moves =
% expect: A->C
% expect: A->B
% expect: C->B
% expect: A->C
% expect: B->A
% expect: B->C
% expect: A->C
% expect: 1023
