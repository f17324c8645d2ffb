% a recursive quicksort that keeps its locals in registers
/qs {
  usereg !a
  :a length 1 le { :a } {
    :a 0 get !p
    [ :a { dup :p lt {} {pop} ifelse } forall ] !lo
    [ :a { dup :p eq {} {pop} ifelse } forall ] !eq
    [ :a { dup :p gt {} {pop} ifelse } forall ] !hi
    :lo qs :eq concat :hi qs concat
  } ifelse
} def
[5 3 9 1 5 7 2 8] qs ==
% expect: [1 2 3 5 5 7 8 9]
