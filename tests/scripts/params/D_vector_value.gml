% a -D value can be a vector
% args: -D center=(1,2,3)
/center (0,0,0) default center == center type =
% expect: (1,2,3)
% expect: vec3type
