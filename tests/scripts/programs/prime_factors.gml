% trial-division factorisation
/factors { [ exch 2 { 1 index 1 eq { exit } if 2 copy mod 0 eq { exch 1 index idiv 1 index } { 1 add } ifelse } loop pop pop ] } def
360 factors == 97 factors == 1001 factors ==
% expect: [2 2 2 3 3 5]
% expect: [97]
% expect: [7 11 13]
