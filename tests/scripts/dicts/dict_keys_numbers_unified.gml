% integer and real keys with equal values are the same key
<< 1 "one" 2.0 "two" >> dup 1.0 get = dup 2 get = length =
% expect: one
% expect: two
% expect: 2
