% dict begin end def load store
/d 10 dict def d length == d type ==
d begin /x 1 def /y 2 def x y add == end
d length == d /x get == d /y get ==
/x 100 def x == d begin x == end x ==
d begin /x load == end /x load ==
% store replaces where the name is defined, def defines in the current dictionary
/z 1 def
5 dict begin /z 2 store currentdict /z known = end z ==
5 dict begin /z 3 def z == end z ==
5 dict begin /w 4 store currentdict /w known = w == end
% nested begin
1 dict begin /a 1 def 1 dict begin /a 2 def a == /b 3 def end a == currentdict /b known = end
% put and get on a dictionary
/e 1 dict def e /k1 1 put e /k2 2 put e /k3 3 put e length == e /k2 get ==
e /k2 20 put e /k2 get == e length ==
% keys of other types
/f 5 dict def f 1 "one" put f 2.5 "two and a half" put f "str" "string key" put f true "yes" put
f 1 get = f 2.5 get = f "str" get = f /str get = f true get = f length ==
f 1.0 get =
% a procedure defined in a dictionary runs when its name is executed
d begin /twice { 2 mul } def 21 twice == end
/twice d /twice get def 4 twice ==
/v1 << /a 1 >> def /v2 v1 def v2 /a 99 put v1 /a get ==
