% copy with a count, index
1 2 3 2 copy pstack clear
1 2 3 0 copy pstack clear
1 2 3 3 copy pstack clear
"a" /b 3.0 3 copy count = clear
1 2 3 0 index pstack clear
1 2 3 2 index pstack clear
10 20 30 40 3 index = clear
10 20 30 1 index = clear
% index copies references to the same composite
[1 2 3] 0 index 1 55 put == 
1 2 3 4 5
0 1 4 { pop 4 index } for pstack clear
/a /b 2 copy eq = clear
1 2 1 copy 2 copy 3 copy pstack clear
