% putinterval of a string into itself, shifted
/s "abcd" def s 1 s 0 3 getinterval putinterval s =
% expect: aabc
