% getinterval of a string shares storage
/s "hello" def s 1 3 getinterval dup = dup 0 69 put = s =
% expect: ell
% expect: Ell
% expect: hEllo
