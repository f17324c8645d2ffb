% -D needs name=value
% args: -D novalue
"never" =
% exit: 2
% expect stderr: name=value
