% copying a string into a longer one returns the filled prefix, and keeps the rest
/s "xyzw" def "ab" s copy = s =
% expect: ab
% expect: abzw
