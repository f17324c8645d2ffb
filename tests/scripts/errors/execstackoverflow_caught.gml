% execstackoverflow can be caught by stopped, and the script goes on
/f {f 1 pop} def {f} stopped = $error /errorname get = "after" =
% expect: true
% expect: execstackoverflow
% expect: after
