% !x pops into register x, :x pushes it
{usereg 5 !x :x :x mul} exec =
% expect: 25
