% storing again replaces the value
{usereg 1 !a 2 !a :a} exec =
% expect: 2
