% huge allocations are errors, never crashes: arrays, strings and dicts
{ 1000000000000 array } stopped = $error /errorname get =
{ 1000000000000 string } stopped = $error /errorname get =
{ 1000000000000 dict } stopped = $error /errorname get =
{ -1 array } stopped = $error /errorname get =
% expect: true
% expect: limitcheck
% expect: true
% expect: limitcheck
% expect: true
% expect: limitcheck
% expect: true
% expect: rangecheck
