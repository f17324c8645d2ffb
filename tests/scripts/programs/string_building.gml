% join numbers into a comma-separated string with cvs and concat
/join {
  /sep exch def /items exch def
  "" items { 20 string cvs exch dup length 0 gt { sep concat } if exch concat } forall
} def
[1 2 3 42] ", " join = [] "-" join length = [1.5 /x "s"] "|" join =
% expect: 1, 2, 3, 42
% expect: 0
% expect: 1.5|x|s
