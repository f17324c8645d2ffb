% n copy with fewer than n values is a stackunderflow (as Ghostscript), not a rangecheck
{1 2 5 copy} stopped = $error /errorname get = pstack
% expect: true
% expect: stackunderflow
% expect: 5
% expect: 2
% expect: 1
