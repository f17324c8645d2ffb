% cvx of a literal name gives an executable name
/a cvx dup == xcheck = /a xcheck =
% expect: a
% expect: true
% expect: false
