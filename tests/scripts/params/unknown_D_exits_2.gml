% a -D name that the script never declares with default is refused: exit 2 and a message
% args: -D nosuch=5
/width 30 default width =
% expect: 30
% exit: 2
% expect stderr: unknown parameter
% expect stderr: nosuch
