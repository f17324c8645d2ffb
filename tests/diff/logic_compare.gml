% eq ne gt ge lt le on numbers, strings, names and other values
1 1 eq = 1 2 eq = 1 1.0 eq = 1.0 1 eq = 2 2.5 eq = 0 -0.0 eq =
"abc" "abc" eq = "abc" "abd" eq = "abc" /abc eq = /abc "abc" eq = /abc /abc eq = /a /b eq =
1 "1" eq = /true true eq = true true eq = true false eq = null null eq =
[1] [1] eq = [1] dup eq = {1} dup eq = mark mark eq =
1 2 ne = 1 1.0 ne = "a" "a" ne = "a" /a ne = /a /b ne =
1 2 gt = 2 1 gt = 2 2 gt = 2.5 2 gt = 2 2.5 gt = -1 -2 gt =
1 2 ge = 2 2 ge = 2.0 2 ge = 3 2.5 ge =
1 2 lt = 2 1 lt = 2 2 lt = 1.5 2 lt = -3 -2.5 lt =
1 2 le = 2 2 le = 3 2 le = 2 2.0 le =
"abc" "abd" lt = "abd" "abc" lt = "ab" "abc" lt = "abc" "ab" lt = "" "a" lt = "a" "a" lt =
"abc" "abd" gt = "b" "abc" gt = "abc" "abc" ge = "abc" "abc" le = "B" "a" lt = "Z" "a" gt =
"abc" "ab" ge = "ab" "abc" le =
"ab" 0 1 getinterval "a" eq =
1 1 eq type == 2 1 gt type ==
