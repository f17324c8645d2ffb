% building text from numbers with cvs and concat
/n 7 def "n = " n 10 string cvs concat " items" concat =
% expect: n = 7 items
