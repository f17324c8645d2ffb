% n array gives n nulls
3 array == 0 array == 2 array length =
% expect: [null null null]
% expect: []
% expect: 2
