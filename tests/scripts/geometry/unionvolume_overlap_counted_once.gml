% The union of two identical prisms has the volume of one.
[ [(0,0,0) (0,0,10)] ] lines dup 1 8 unionvolume /volume get
exch dup joinlines 1 8 unionvolume /volume get
div 1000 mul round cvi ==
% expect: 1000
