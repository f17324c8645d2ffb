% a call in tail position takes no execution stack: a million-deep countdown finishes
/down {dup 0 gt {1 sub down} if} def
1000000 down =
% expect: 0
