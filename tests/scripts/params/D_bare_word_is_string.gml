% a bare word such as cm is a string
% args: -D units=cm
/units "mm" default units = units type =
% expect: cm
% expect: stringtype
