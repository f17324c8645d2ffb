% a caught error does not change the exit status
{nosuch} stopped = "done" =
% expect: true
% expect: done
% exit: 0
