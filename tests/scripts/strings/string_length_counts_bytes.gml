% length counts bytes; escapes are one byte each
"a\nb" length = "\\" length = "" length =
% expect: 3
% expect: 1
% expect: 0
