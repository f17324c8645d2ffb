% sin and cos take degrees
0 sin = 90 sin = 180 cos = 30 sin = 60 cos = 45 sin = 360 cos = -90 sin =
% expect: 0.0
% expect: 1.0
% expect: -1.0
% expect: 0.5
% expect: 0.5
% expect: 0.707106781187
% expect: 1.0
% expect: -1.0
