% how strings with special characters print with = == print, pstack and stack
"a\0b" == "cr\r" == "tab\t" == "nl\n" == "q\"q" == "b\\s" ==
"(balanced)" == "open(" == "close)" == ")(" == "((x))" ==
"é" == "é" length ==
"\0" length == 3 string ==
"a\tb" = "x\\y" = "say \"hi\"" =
"line1\nline2" =
"no newline" print "\n" print
"" print "" = "" ==
"open( " print "close)" =
"a" "b" "c" pstack stack clear
[ "x" [ "y" ] ] == [ "x" [ "y" ] ] =
"%" == "%%" = "100%" print "\n" print
/s 4 string def s 0 1 put s 1 127 put s 2 255 put s 3 10 put s == s length ==
