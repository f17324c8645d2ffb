% a string can hold a raw newline
"one
two" = "one
two" length =
% expect: one
% expect: two
% expect: 7
