% vector2 and vector3 build vectors from numbers
1 2 vector2 == 1 2 3 vector3 == 0.5 -1 vector2 type =
% expect: (1,2)
% expect: (1,2,3)
% expect: vec2type
