% = == print pstack stack on the core types
1 = 1 ==
-42 = -42 ==
2.5 = 2.5 ==
-0.125 = -0.125 ==
3.0 = 3.0 ==
1e10 = 1e-3 ==
true = false ==
null = null ==
"hello world" = "hello world" ==
"quote\"d" = "quote\"d" ==
"back\\slash" = "back\\slash" ==
"tab\there" == "nl\nthere" ==
"" = "" ==
/name = /name ==
[1 2.5 "s" /n true null [3]] ==
[1 2 3] =
{1 2 add} ==
{1 2 add} =
{ {1} {2} ifelse } ==
mark ==
"no newline" print " here\n" print
"a" print "b" print "\n" print
1 2.5 "three" /four true null [5] pstack
stack
clear pstack
"end" =
