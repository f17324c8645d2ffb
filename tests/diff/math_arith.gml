% add sub mul div: integer and real mixing, result types
1 2 add == 1 2.0 add == 1.5 2.5 add == -3 3 add ==
10 3 sub == 3 10 sub == 2.5 0.5 sub == 1 0.5 sub ==
6 7 mul == -6 7 mul == 2.5 4 mul == 0.5 0.5 mul ==
6 3 div == 7 2 div == 1 3 div == -1 4 div == 2.5 0.5 div == 0 5 div ==
1 3 div 3 mul ==
100000 100000 mul ==
123456789 1000 mul ==
-2147483648 -1 mul ==
2147483647 1 add ==
1 2 add type == 1 2.0 add type == 6 3 div type == 2 2 mul type ==
0.1 0.2 add == 1e10 1 add == 1e-10 2 mul ==
1 1 1 1 add add add 4 eq =
5 neg 3 sub ==
17 dup mul dup mul ==
2.0 3 mul 6 eq =
