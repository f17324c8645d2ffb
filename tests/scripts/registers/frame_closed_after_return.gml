% registers are gone when their procedure returns
{usereg 1 !a} exec {:a} stopped = $error /errorname get =
% expect: true
% expect: undefined
