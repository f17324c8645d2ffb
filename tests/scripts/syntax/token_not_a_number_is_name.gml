% something that looks almost like a number is a name
/1e 5 def /0x10 6 def 1e 0x10 add =
% expect: 11
