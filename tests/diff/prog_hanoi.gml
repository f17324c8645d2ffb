% Tower of Hanoi: count the moves, and print the moves for 3 discs
/moves 0 def
/hanoi { % n from to via ->
  /via exch def /to exch def /from exch def /n exch def
  n 0 gt {
    n from to via % save the frame on the operand stack
    n 1 sub from via to hanoi
    /via exch def /to exch def /from exch def /n exch def
    /moves moves 1 add def
    n 1 sub via to from hanoi
  } if } def
1 1 10 { /moves 0 def /A /C /B hanoi moves = } for
/show { /via exch def /to exch def /from exch def /n exch def
  n 0 gt {
    n from to via
    n 1 sub from via to show
    /via exch def /to exch def /from exch def /n exch def
    "move " print n 8 string cvs print " from " print from 8 string cvs print " to " print to =
    n 1 sub via to from show
  } if } def
3 /A /C /B show
% the closed form
[ 1 1 10 { 2 exch exp cvi 1 sub } for ] ==
