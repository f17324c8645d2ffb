% exit in a procedure called from a loop still leaves that loop
/stopper {dup 3 ge {exit} if} def
0 {1 add stopper} loop =
% expect: 3
