% xcheck: procedures, executable names and operators are executable; data is not
{1} xcheck = [1] xcheck = /add load xcheck = 5 xcheck = "s" xcheck = "s" cvx xcheck =
% expect: true
% expect: false
% expect: true
% expect: false
% expect: false
% expect: true
