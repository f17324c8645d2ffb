% get and put out of range in a bound procedure: rangecheck, and strings take 0..255 only
/a 3 array def /s 2 string def
{ {a 3 get} bind exec } stopped = clear { {s 0 256 put} bind exec } stopped = clear
{ s 1 65 put s 1 get = a 2 "x" put a 2 get = } bind exec
% expect: true
% expect: true
% expect: 65
% expect: x
