% a procedure given to stopped is nested, so it sees the registers
{usereg 1 !a {:a 1 add !a} stopped :a} exec = =
% expect: 2
% expect: false
