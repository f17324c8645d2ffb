% building strings with putinterval, cvs and getinterval
/buf 100 string def /len 0 def
/append { % string ->
  dup length exch buf len 3 -1 roll putinterval /len exch len add def } def
"Numbers:" append
1 1 10 { " " append 8 string cvs append } for
buf 0 len getinterval =
buf 0 len getinterval length ==
% reverse a string
/rev { dup length string /out exch def /src exch def
  0 1 src length 1 sub { /i exch def out src length 1 sub i sub src i get put } for out } def
"hello, world" rev =
"" rev == "a" rev ==
% join with a separator
/join { % array sep -> string
  /sep exch def /parts exch def
  /total 0 parts { length add } forall parts length 1 sub sep length mul add def
  /res total dup 0 lt { pop 0 } if string def /pos 0 def
  parts { /p exch def
    pos 0 gt { res pos sep putinterval /pos pos sep length add def } if
    res pos p putinterval /pos pos p length add def } forall res } def
[ "alpha" "beta" "gamma" ] ", " join =
[ "one" ] "-" join =
[ ] "-" join length ==
% upper case
/upper { dup length string copy /u exch def
  0 1 u length 1 sub { /i exch def u i get dup 97 ge exch 122 le and { u i u i get 32 sub put } if } for u } def
"Hello, World 42!" upper =
% repeat a string n times
/times { /n exch def /t exch def /r t length n mul string def
  0 1 n 1 sub { r exch t length mul t putinterval } for r } def
"ab" 5 times = "xyz" 0 times length ==
