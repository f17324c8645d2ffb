% [ ] { } << >> are delimiters: no spaces needed around them
[1[2]3]== {1{2}3}== <</a 1>>/a get =
% expect: [1 [2] 3]
% expect: {1 {2} 3}
% expect: 1
