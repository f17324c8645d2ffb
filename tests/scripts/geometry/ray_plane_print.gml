% Rays and planes print in short form; a zero direction is refused.
(0,0,0) (0,0,1) ray ==
(1,2,3) (0,1,0) plane ==
{ (0,0,0) (0,0,0) ray } stopped == $error /errorname get ==
% expect: -ray:(0,0,0)->(0,0,1)-
% expect: -plane:(1,2,3) n(0,1,0)-
% expect: true
% expect: /rangecheck
