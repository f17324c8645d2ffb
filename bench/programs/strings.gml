% strings.gml: builds text in a buffer from numbers with cvs, putinterval and getinterval.
/buf 65536 string def /tmp 20 string def /n 0 def /total 0 def
0 1 4000000 {
  tmp cvs /s exch def
  n s length add 65536 gt { /total total n add def /n 0 def } if
  buf n s putinterval
  /n n s length add def
} for
/total total n add def
total = buf 0 20 getinterval =
