{usereg 5 !x {:x 1 add !x} 7 !x exec :x} exec ==
/f { usereg !b !a :a :b add :a :b mul } def 3 4 f
/g { usereg { 1 } !p :p :p add } def g
{ usereg :undefinedreg } stopped pop
{ usereg 1 !a { usereg 2 !a :a } exec :a } exec
!nothing
