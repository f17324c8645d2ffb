% the counter pushed by for is a copy: changing it does not change the loop
0 1 4 {10 add} for pstack
% expect: 14
% expect: 13
% expect: 12
% expect: 11
% expect: 10
