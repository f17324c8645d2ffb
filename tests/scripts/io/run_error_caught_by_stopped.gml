% an error inside a file that is run unwinds to the stopped around run
{"helpers/stops.inc" run} stopped = $error /errorname get = "after" =
% expect: in stops.inc
% expect: true
% expect: undefined
% expect: after
