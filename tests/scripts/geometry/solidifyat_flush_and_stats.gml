% solidifyat cuts ends on the plane flat and counts what it built.
[ [(0,0,0) (0,0,10)] [(0,0,10) (10,0,10)] ] lines 1 8 (0,0,0) (0,0,1) plane solidifyat
dup /struts get == dup /pieces get == /fallback_nodes get ==
dup meshinfo /closed get == bbox pop getZ 1000 mul round cvi ==
% expect: 2
% expect: 1
% expect: 0
% expect: true
% expect: 0
