% cvn makes any text a name, even empty or with spaces
"a b" cvn == "" cvn == "" cvn length =
% expect: /a b
% expect: /
% expect: 0
