% an error nobody catches ends the run with a failure; the output before it must agree
"before the error" =
1 2 add ==
/f { [1 2 3] 10 get } def
f
"never printed" =
