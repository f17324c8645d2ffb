% exit with no loop to leave
{ exit } stopped == $error /errorname get ==
{ { exit } exec } stopped == $error /errorname get ==
/p { exit } def { p } stopped == $error /errorname get ==
% exit inside a loop inside stopped is fine
{ { exit } loop "left the loop" = } stopped ==
% stop inside a loop goes to stopped, not to the loop
{ { stop } loop "not here" = } stopped ==
% stopped itself is not a loop for exit
{ 3 { { exit } stopped } repeat } stopped pstack clear
