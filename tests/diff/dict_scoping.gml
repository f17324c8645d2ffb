% the dictionary stack gives dynamic scoping
/x "global" def
/show { x = } def
show
5 dict begin /x "local" def show end
show
% a procedure that opens its own dictionary for locals
/sumsq { 3 dict begin /b exch def /a exch def a a mul b b mul add end } def
3 4 sumsq == /a where { pop "leaked" = } { "no leak" = } ifelse
% store finds the definition lower on the dictionary stack
/counter 0 def
/bump { /counter counter 1 add store } def
5 dict begin bump bump /counter where pop currentdict eq = end counter ==
% a dictionary as an object with methods
/account << /balance 100 /deposit { /balance exch balance add def } >> def
account begin 50 deposit 25 deposit balance == end
account /balance get ==
% load through the stack, innermost first
/v 1 def 1 dict begin /v 2 def 1 dict begin /v load == end /v load == end /v load ==
% begin the same dictionary twice
/d 2 dict def d begin d begin /w 9 def end w == end d /w get ==
% known versus where
1 dict begin /k 1 def currentdict /k known = /k where { pop true } { false } ifelse = end
/k where { pop "k" = } { "no k" = } ifelse
