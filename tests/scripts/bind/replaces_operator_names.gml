% bind puts operators in place of their names, so later redefinitions do not matter
/f {add} bind def /add {sub} def 5 3 f = 5 3 add =
% expect: 8
% expect: 2
