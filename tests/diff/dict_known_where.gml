% known undef where currentdict
/d << /a 1 /b 2 >> def
d /a known = d /c known = d "a" known = 
d /a undef d /a known = d length ==
d /nothere undef d length ==
/g 5 def /g where { /g get == } { "no" = } ifelse
/nosuchname where { pop "yes" = } { "no" = } ifelse
/add where { pop "add is defined" = } if
/d2 3 dict def d2 begin /inner 7 def
/inner where { /inner get == } if
/inner where { currentdict eq = } if
end
/inner where { pop "still" = } { "gone" = } ifelse
currentdict type == currentdict /d known = currentdict /g known =
5 dict dup begin currentdict eq = end
/cd currentdict def cd /newkey 3 put newkey ==
currentdict /newkey undef /newkey where { pop "defined" = } { "undefined" = } ifelse
d2 /inner undef d2 length == d2 /inner known =
<< 1 2 >> 1 known = << 1 2 >> 1.0 known =
