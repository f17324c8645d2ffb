% exit leaves only the innermost loop
1 1 3 {
  /i exch def
  0 {1 add dup 2 ge {exit} if} loop
  i exch 2 copy pop = =
} for
% expect: 1
% expect: 2
% expect: 2
% expect: 2
% expect: 3
% expect: 2
