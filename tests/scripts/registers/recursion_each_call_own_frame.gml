% recursive calls each have their own registers
/fact {usereg !n :n 1 le {1} {:n 1 sub fact :n mul} ifelse} def
5 fact = 10 fact =
% expect: 120
% expect: 3628800
