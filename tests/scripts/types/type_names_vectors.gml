% vectors have their own types
(1,2) type = (1,2,3) type =
% expect: vec2type
% expect: vec3type
