% quit ends the program with success at once
"one" =
/f { "two" = quit "never" = } def
1 2 3
{ f } stopped "never" =
"never" =
