% base#digits integers, as in PostScript
16#ff = 2#1010 = 8#777 = 36#z = 16#FF =
% expect: 255
% expect: 10
% expect: 511
% expect: 35
% expect: 255
