% without -D, default defines the name with the given value
/width 30 default width =
% expect: 30
