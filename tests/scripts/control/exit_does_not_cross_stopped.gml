% exit cannot leave a loop from inside stopped: it is an invalidexit caught by stopped
{ {exit} stopped = $error /errorname get = exit } loop "out" =
% expect: true
% expect: invalidexit
% expect: out
