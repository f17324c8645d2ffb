% .a.b is a path token; .5 is still a number
{.a.b} == .5 =
% expect: {.a.b}
% expect: 0.5
