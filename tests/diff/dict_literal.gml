% << >> dictionary literals
<< >> length == << /a 1 /b 2 /c 3 >> length ==
<< /a 1 /a 2 >> dup length == /a get ==
<< /x 1 2 add /y [1 2] >> dup /x get == /y get ==
<< /n << /m 5 >> >> /n get /m get ==
/d << /p { 3 4 add } >> def d /p get exec ==
d begin p == end
<< 1 "one" /two 2 "three" 3 >> dup 1 get = dup /two get == /three get ==
<< >> type == << /k null >> /k get ==
mark /a 1 /b 2 >> length ==
{ << /a >> } stopped pstack clear $error /errorname get ==
