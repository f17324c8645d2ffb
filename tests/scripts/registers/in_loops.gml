% registers work inside loop bodies of the usereg procedure
{usereg 0 !s [1 2 3 4] {:s add !s} forall 1 1 10 {:s add !s} for :s} exec =
% expect: 65
