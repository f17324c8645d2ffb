% names may contain characters that are not delimiters
/a.b 1 def /x-y 2 def /$z 3 def /1st 4 def a.b x-y add $z add 1st add =
% expect: 10
