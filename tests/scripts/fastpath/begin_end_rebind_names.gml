% begin and end change what a name means, also when the lookup was cached just before
/x 1 def /d1 << /x 2 >> def /d2 << /y 3 >> def
/show { x = } def
show d1 begin show d2 begin show end show end show
d1 begin /x 5 def show end show d1 /x get =
% expect: 1
% expect: 2
% expect: 2
% expect: 2
% expect: 1
% expect: 5
% expect: 1
% expect: 5
