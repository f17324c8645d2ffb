% keeplargest keeps only the piece with the most struts, also when another piece touches the box
% (keepconnected keeps both).
[ [(0,0,0) (5,5,5)] [(5,5,5) (10,10,10)] [(0,10,0) (1,9,0)] ] lines !l
:l (0,0,0) (10,10,10) keeplargest == == segments ==
:l (0,0,0) (10,10,10) keepconnected pop pop length ==
% expect: 1
% expect: 1
% expect: [[(0,0,0) (5,5,5)] [(5,5,5) (10,10,10)]]
% expect: 3
