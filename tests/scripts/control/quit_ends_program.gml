% quit ends the script at once with status 0, leaving the rest unrun
"one" = {"two" = quit "three" =} exec "four" =
% expect: one
% expect: two
% exit: 0
