% put stores a character code into a string
/s "cat" def s 0 98 put s = s 2 116 put s =
% expect: bat
% expect: bat
