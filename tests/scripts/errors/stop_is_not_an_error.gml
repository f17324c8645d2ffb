% stop is not an error: errorname keeps the last real error
{1 0 div} stopped clear {stop} stopped = $error /errorname get =
% expect: true
% expect: undefinedresult
