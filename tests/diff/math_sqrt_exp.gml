% sqrt and exp, with their edge cases
0 sqrt == 1 sqrt == 4 sqrt == 2 sqrt == 2.25 sqrt == 1e-4 sqrt == 1e10 sqrt ==
16 sqrt type ==
2 3 exp == 2 0 exp == 0 2 exp == 1 100 exp == 2 -1 exp == 2 -2 exp ==
-2 3 exp == -2 2 exp == -2 -1 exp == 4 0.5 exp == 9 0.5 exp ==
2.5 2 exp == 10 3 exp == 10 -3 exp == 2 10 exp == 2 0.5 exp ==
2 3 exp type == 0 0 exp == 0.0 0 exp == 8 1 3 div exp ==
1.5 3.5 exp == 100 0.25 exp == 0 0.5 exp ==
