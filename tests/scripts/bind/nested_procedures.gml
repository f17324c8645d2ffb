% bind also binds procedures nested inside
/f {{add} exec} bind def /add {sub} def 5 3 f =
% expect: 8
