1 2 add 3 mul 4 sub 2 div == 7 3 idiv 7 3 mod -7 abs neg 2.5 ceiling 2.5 floor 2.5 round 2.7 truncate
16#ff 8#17 2#1011 1e3 1.5E-2 -.5 +4 9223372036854775807 1 add
1 2 3 3 copy 4 index 5 2 roll exch dup pop count mark 1 2 counttomark cleartomark pstack clear
2 sqrt 1 exp 10 ln 100 log 30 sin 60 cos 1 1 atan 3.7 cvi 3 cvr 12345 srand rand rrand pop pop pop
