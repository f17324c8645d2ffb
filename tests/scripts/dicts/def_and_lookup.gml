% def binds a name in the current dictionary; executing the name pushes the value
/x 42 def x = /y {x 1 add} def y =
% expect: 42
% expect: 43
