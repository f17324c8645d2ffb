% seeds below 1 and above 2^31-2 are brought into range, as Ghostscript does
0 srand rrand = -5 srand rrand = 2147483647 srand rrand =
% expect: 1
% expect: 6
% expect: 2147483646
