% an index past the end is a rangecheck; the operands stay
{[1 2] 2 get} stopped = $error /errorname get = pstack
% expect: true
% expect: rangecheck
% expect: 2
% expect: [1 2]
