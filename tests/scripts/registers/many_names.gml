% many registers in one frame
{usereg 1 !a 2 !b 3 !c 4 !d 5 !e :a :b add :c add :d add :e add} exec =
% expect: 15
