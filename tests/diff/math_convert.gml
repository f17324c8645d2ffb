% cvi and cvr on numbers and strings
3 cvi == 3.7 cvi == -3.7 cvi == 0.5 cvi == -0.5 cvi == 1e6 cvi == 2.0 cvi ==
3 cvr == -3 cvr == 2.5 cvr == 0 cvr ==
"42" cvi == "-17" cvi == "3.99" cvi == "-3.99" cvi == " 12 " cvi == "1e3" cvi ==
"2.5" cvr == "-4" cvr == "1e2" cvr == "0.125" cvr == " 7 " cvr ==
3 cvi type == 3.5 cvi type == 3 cvr type == "5" cvi type == "5" cvr type ==
7 cvr cvi == 7.9 cvr cvi ==
"16#FF" cvi ==
"8#17" cvi ==
