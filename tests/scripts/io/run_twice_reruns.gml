% running a file twice runs it twice
"helpers/defs.inc" run "helpers/defs.inc" run count =
% expect: 2
