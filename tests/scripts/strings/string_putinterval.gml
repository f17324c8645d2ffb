% putinterval copies a string into another
/s "abcdef" def s 2 "XY" putinterval s = s 0 "" putinterval s =
% expect: abXYef
% expect: abXYef
