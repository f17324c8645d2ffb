% length of arrays, strings, dictionaries and names
[1 2 3] length = "hello" length = << /a 1 /b 2 >> length = /abc length = 5 dict length = "" length =
% expect: 3
% expect: 5
% expect: 2
% expect: 3
% expect: 0
% expect: 0
