% cvs writes the text form into a string and returns the used part
123 10 string cvs == -1.5 10 string cvs == true 5 string cvs == 2.0 5 string cvs ==
% expect: "123"
% expect: "-1.5"
% expect: "true"
% expect: "2.0"
