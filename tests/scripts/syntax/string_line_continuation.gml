% a backslash at the end of a line inside a string joins the lines
"line\
cont" =
% expect: linecont
