% a script runs a library file (found next to it) and uses its definitions
"helpers/mathlib.inc" run
5 square = 3 4 hypot = 10 clamp01 = -2 clamp01 = 0.5 clamp01 =
% expect: 25
% expect: 5.0
% expect: 1
% expect: 0
% expect: 0.5
