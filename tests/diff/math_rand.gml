% rand after srand follows Ghostscript's Park-Miller generator exactly
1 srand rrand == rand == rand == rand == rrand ==
42 srand [ 10 { rand } repeat ] ==
12345 srand rand 100 mod == rand 100 mod == rand 100 mod ==
0 srand rrand == rand == rand ==
2147483646 srand rand == rand ==
-5 srand rrand == rand ==
7 srand rand pop rrand dup srand rand exch srand rand eq =
99 srand 0 1000 { rand add } repeat ==
1 srand rand type == rrand type ==
% a reseed repeats the sequence
17 srand rand rand rand 17 srand rand rand rand
pstack clear
