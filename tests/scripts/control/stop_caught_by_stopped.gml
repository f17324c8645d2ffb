% stop ends the stopped procedure early and stopped pushes true
{1 stop 2} stopped = =
{3} stopped = =
% expect: true
% expect: 1
% expect: false
% expect: 3
