% atan num den -> degrees in [0,360), in every quadrant and on the axes
0 1 atan == 1 1 atan == 1 0 atan == 1 -1 atan == 0 -1 atan ==
-1 -1 atan == -1 0 atan == -1 1 atan ==
1 2 atan == 2 1 atan == -2 1 atan == 2 -1 atan == -1 -2 atan ==
3 4 atan == -3 4 atan == 3 -4 atan == -3 -4 atan ==
0.5 0.5 atan == 1e-3 1 atan == 1 1e-3 atan ==
1.0 1.732050808 atan == 1.732050808 1.0 atan ==
0 5 atan type == 1 1 atan type ==
0 -5.5 atan == 7 0 atan == -7 0 atan ==
