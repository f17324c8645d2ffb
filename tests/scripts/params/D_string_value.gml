% a quoted -D value is a string
% args: -D 'label="hello world"'
/label "none" default label =
% expect: hello world
