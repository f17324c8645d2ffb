% scaleunits turns a mesh in cm into millimetres; its volume grows 1000 times.
"cube.inc" run
unitcube "cm" scaleunits volume ==
unitcube "in" scaleunits bbox exch pop ==
% expect: 1000.0
% expect: (25.4,25.4,25.4)
