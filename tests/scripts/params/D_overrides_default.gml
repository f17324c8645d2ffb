% -D sets the value that default then uses
% args: -D width=7
/width 30 default width =
% expect: 7
