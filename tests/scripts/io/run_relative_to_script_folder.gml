% run takes a relative path from the running script's folder, not the current directory;
% definitions and stack values from the file stay, and the file can run files next to itself
"helpers/defs.inc" run
= fromdefs = fromnested =
% expect: left on the stack
% expect: 42
% expect: 7
