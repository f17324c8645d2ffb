% an uncaught error right after print with no newline; the partial line must still appear
0 1 10 { dup = } for
"partial " print "line" print
[ 1 2 3 ] { 0 1 5 { 1 index exch div pop } for } forall
"never printed" =
