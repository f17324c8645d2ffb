% counttomark with no mark: unmatchedmark, and the stack stays as it was
{1 2 counttomark} stopped = $error /errorname get = count =
% expect: true
% expect: unmatchedmark
% expect: 2
