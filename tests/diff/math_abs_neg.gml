% abs and neg keep the type
5 abs == -5 abs == 0 abs == 2.5 abs == -2.5 abs == -0.0 abs ==
5 neg == -5 neg == 0 neg == 2.5 neg == -2.5 neg ==
-5 abs type == -2.5 abs type == 5 neg type == 2.5 neg type ==
-9223372036854775807 abs ==
9223372036854775807 neg ==
3 neg neg == 1.25 neg abs ==
