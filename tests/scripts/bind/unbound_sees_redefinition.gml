% without bind, a procedure looks names up when it runs
/f {add} def /add {sub} def 5 3 f =
% expect: 2
