% num den atan gives the angle of (den, num) in degrees, in [0, 360)
1 1 atan = 0 1 atan = 1 0 atan = 0 -1 atan = -1 0 atan = -1 -1 atan = 1 -1 atan =
% expect: 45.0
% expect: 0.0
% expect: 90.0
% expect: 180.0
% expect: 270.0
% expect: 225.0
% expect: 135.0
