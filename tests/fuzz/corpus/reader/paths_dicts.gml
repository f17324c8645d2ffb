/d << /a << /b << /c 42 >> >> /s "str" /v (1,2,3) >> def
d .a.b.c == d .s d .v
d /a get /b known d /zz known
/e 10 dict def e begin /x 1 def /y 2 def x y add end
e /x undef e length currentdict /e where pop /e load pop
/x 5 store countdictstack d { pop pop } forall
d .a.missing
