% exit from a loop inside a usereg procedure keeps the frame for the rest of the procedure
{usereg 3 !k {:k 1 sub !k :k 0 le {exit} if} loop :k} exec =
% expect: 0
