[ (0,0,0) (1,1,1) ray (0,0,0) (1,2,1) ray ] (0,0,0) (10,10,10) clip pop
[[(0,0,0) (10,0,0)] [(0,0,0) (0,10,0)]] lines dup bbox pop pop
(5,0,0) (1,0,0) plane split 0.5 6 prism dup volume pop meshinfo pop
[(0,0,0) (1,0,0) (0,1,0) (0,0,1)] [[0 2 1] [0 1 3] [0 3 2] [1 2 3]] meshfrom
dup (1,2,3) translate 2 scale dup "cm" scaleunits
dup (0.2,0.2,-5) (0,0,1) ray cast pop
[[(0.2,0.2,-5) (0.2,0.2,5)]] lines 1 index carve
[[(0.2,0.2,-5) (0.2,0.2,5)]] lines 2 index 0.1 erode
segments [[(0,0,0) (0,0,1)]] lines dup joinlines 0.5 8 unionvolume
