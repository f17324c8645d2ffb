% ifelse picks one of two procedures
true {"yes"} {"no"} ifelse = false {"yes"} {"no"} ifelse = 3 5 lt {1} {2} ifelse =
% expect: yes
% expect: no
% expect: 1
