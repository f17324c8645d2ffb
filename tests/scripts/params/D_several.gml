% several -D options
% args: -D a=1 -D b=2
/a 10 default /b 20 default /c 30 default a b add c add =
% expect: 33
