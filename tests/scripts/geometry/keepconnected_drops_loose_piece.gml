% keepconnected keeps the pieces that touch the box (a crossing joins them) and drops a loose one.
[ [(0,0,0) (5,5,5)] [(5,5,5) (10,10,10)] [(4,6,5) (6,4,5)] [(2,2,8) (3,3,8)] ] lines
(0,0,0) (10,10,10) keepconnected
== == length ==
% expect: 1
% expect: 1
% expect: 3
