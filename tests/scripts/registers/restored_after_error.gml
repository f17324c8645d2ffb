% an error caught inside a nested frame closes that frame: the outer registers are intact
{usereg 1 !a {usereg 2 !a 1 0 div} stopped = clear :a} exec =
% expect: true
% expect: 1
