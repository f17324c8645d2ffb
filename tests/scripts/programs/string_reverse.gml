% reverse a string into a new one
/rev { dup length string /out exch def /src exch def
  0 1 src length 1 sub { /i exch def out src length 1 sub i sub src i get put } for out } def
"hello" rev = "ab" rev = "" rev length =
% expect: olleh
% expect: ba
% expect: 0
