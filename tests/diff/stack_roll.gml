% roll with positive, negative, zero, large and wrapping shifts
1 2 3 3 1 roll pstack clear
1 2 3 3 -1 roll pstack clear
1 2 3 3 0 roll pstack clear
1 2 3 3 3 roll pstack clear
1 2 3 3 4 roll pstack clear
1 2 3 3 -4 roll pstack clear
1 2 3 3 -7 roll pstack clear
1 2 3 4 5 5 2 roll pstack clear
1 2 3 4 5 5 -2 roll pstack clear
1 2 3 4 5 3 1 roll pstack clear
1 2 3 4 5 3 -1 roll pstack clear
1 2 3 4 5 0 0 roll pstack clear
1 2 3 4 5 0 3 roll pstack clear
1 2 3 4 5 1 5 roll pstack clear
"a" /b 3.5 true 4 2 roll pstack clear
% roll as exch
1 2 2 1 roll pstack clear
% rotating many times returns the start
1 2 3 4 5 6 7 8 9 10 1 1 30 { pop 10 3 roll } for pstack clear
1 2 3 4 5 6 7 8 9 10 10 -33 roll pstack clear
1 2 3 4 5 6 7 8 9 10 10 1000 roll pstack clear
