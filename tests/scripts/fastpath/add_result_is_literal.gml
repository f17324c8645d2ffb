% the sum of an executable integer is a literal integer, in a bound procedure as at top level
/f { 5 cvx 1 add xcheck = 5 cvx 1 lt xcheck = } bind def f
% expect: false
% expect: false
