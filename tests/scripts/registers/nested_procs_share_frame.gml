% procedures nested inside the usereg procedure share its registers (DESIGN's example)
{usereg 5 !x {:x 1 add !x} 7 !x exec :x} exec =
% expect: 8
