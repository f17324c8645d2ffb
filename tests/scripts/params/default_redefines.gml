% default defines the name in the current dictionary
/w 1 def /w 2 default w = userdict /w get =
% expect: 2
% expect: 2
