% length null
"abc" length == "" length == [1 2 3] length == [] length == {1 2} length ==
/name length == /a length == << /a 1 /b 2 >> length == 10 dict length ==
5 array length == 5 string length == "a\nb" length == "\\\"" length ==
null == null type == null null eq = null 0 eq = null xcheck =
[ null null ] == 3 array == 3 array 0 get == 3 array { null eq } forall pstack clear
/d 3 dict def d /k null put d /k get == d /k known =
{ null } exec == null cvlit == null exec pstack clear
