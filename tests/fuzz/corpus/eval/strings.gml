"hello\n\tworld \"quoted\" back\\slash \0 nul" dup length exch print
"abc" 1 get 10 string dup 0 "xyz" putinterval "a" "b" concat
"hello" 1 3 getinterval cvn cvx xcheck /name 10 string cvs 123 20 string cvs 3.5 10 string cvs
"1 2 add" cvx exec "abc" "abc" eq "line\
continued" = 42 = (1,2) == "x" type == null ==
