% a count past the end of the array, from a non-zero index, is a rangecheck (not a huge interval)
{[1 2 3] 2 9223372036854775807 getinterval} stopped = $error /errorname get =
% expect: true
% expect: rangecheck
