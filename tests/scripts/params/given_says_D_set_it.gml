% given: whether -D set a parameter, even to the default's own value; false for one it left alone
% args: -D a=0.5 -D b=auto
/a 0.5 default /b 0.5 [ "auto" ] defaultor /c 0.5 default
/a given == /b given == /c given == /nosuch given ==
a ==
% expect: true
% expect: true
% expect: false
% expect: false
% expect: 0.5
