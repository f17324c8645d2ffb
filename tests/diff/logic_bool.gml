% and or xor not on booleans and integers, true false
true true and = true false and = false true and = false false and =
true true or = true false or = false true or = false false or =
true true xor = true false xor = false true xor = false false xor =
true not = false not =
12 10 and == 12 10 or == 12 10 xor == 0 not == 5 not == -1 not ==
255 15 and == 256 1 or == -1 255 and == -8 7 or == 7 -1 xor ==
true type == false type == 5 not type ==
1 2 lt 3 4 lt and = 1 2 gt 3 4 lt or = 1 2 gt not =
true false and true or not =
16#F0 16#0F or ==
