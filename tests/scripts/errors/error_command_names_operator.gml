% $error /command is the failing operator
{1 "a" add} stopped pop $error /command get 20 string cvs = clear
{[1] 3 get} stopped pop $error /command get 20 string cvs =
% expect: add
% expect: get
