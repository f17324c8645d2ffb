% a stack-based evaluator for RPN token lists, with a dictionary of operations
/ops << /+ {add} /- {sub} /* {mul} /div {div} >> def
/evalrpn {
  { dup type /stringtype eq {
      dup cvn ops exch known { cvn ops exch get exec } { cvi } ifelse
    } if } forall
} def
["3" "4" "+" "2" "*"] evalrpn =
["10" "2" "8" "*" "+" "3" "-"] evalrpn =
["1" "2" "-" "4" "div"] evalrpn =
% expect: 14
% expect: 23
% expect: -0.25
