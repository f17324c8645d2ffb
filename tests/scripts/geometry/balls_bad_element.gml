% balls wants [(x,y,z) radius] elements, with a radius of 0 or more.
[ [(0,0,0) -1] ] balls
% expect error: rangecheck in 'balls'
