% solidify joins struts that share a node into one closed shell (prisms would be two).
[ [(0,0,0) (10,0,0)] [(10,0,0) (10,10,0)] ] lines dup 1 8 solidify meshinfo dup /closed get == dup /components get == /oriented get ==
1 8 prism meshinfo /components get ==
% expect: true
% expect: 1
% expect: true
% expect: 2
