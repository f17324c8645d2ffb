% ceiling floor round truncate on integers and reals, halves and negatives
[ 2.5 -2.5 3.5 -3.5 0.5 -0.5 1.5 -1.5 2.4 -2.4 2.6 -2.6 0.0 7.0 -7.0 0.49999 ] {
  /x exch def
  x ceiling == x floor == x round == x truncate ==
} forall
5 ceiling == 5 floor == 5 round == 5 truncate ==
-5 ceiling == -5 floor == -5 round == -5 truncate ==
5 round type == 5.5 round type == 5.5 floor type == -5 truncate type ==
1e6 0.5 add round == -1e6 0.5 sub round ==
123.456 100 mul round 100 div ==
-0.4 round == -0.6 round == -0.4 ceiling == 0.4 floor ==
