% the innermost stopped catches; the outer one finishes normally
{ {nosuch} stopped "inner" = = } stopped "outer" = =
% expect: inner
% expect: true
% expect: outer
% expect: false
