% refuse is an ordinary rangecheck for stopped
{"bad input" refuse} stopped = $error /errorname get = count =
% expect: true
% expect: rangecheck
% expect: 1
