% cvs writes a vector's text form
(1,2.5,3) 20 string cvs == (0.5,-1) 20 string cvs length =
% expect: "(1,2.5,3)"
% expect: 8
