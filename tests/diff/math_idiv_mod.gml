% idiv truncates toward zero, mod has the sign of the dividend
7 2 idiv == -7 2 idiv == 7 -2 idiv == -7 -2 idiv ==
7 2 mod == -7 2 mod == 7 -2 mod == -7 -2 mod ==
6 3 idiv == 6 3 mod == 0 5 idiv == 0 5 mod ==
1 5 idiv == -1 5 idiv == 1 5 mod == -1 5 mod ==
100 7 idiv == 100 7 mod == -100 7 idiv == -100 7 mod ==
1000000007 13 idiv == 1000000007 13 mod ==
% the identity a = (a idiv b) * b + (a mod b)
[ -9 -5 -1 0 1 4 9 ] { /a exch def
  [ -4 -3 3 4 ] { /b exch def
    a b idiv b mul a b mod add a eq not { "fail" = a = b = } if
  } forall } forall
"identity ok" =
7 2 idiv type == -7 2 mod type ==
