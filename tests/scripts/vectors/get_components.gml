% getX getY getZ give components as reals
(1,2,3) getX = (1,2,3) getY = (1,2,3) getZ = (7,8) getY = (1,2,3) getX type =
% expect: 1.0
% expect: 2.0
% expect: 3.0
% expect: 8.0
% expect: realtype
