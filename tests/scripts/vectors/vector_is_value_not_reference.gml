% vectors are values: putX on a copy leaves the original alone
/a (1,2,3) def /b a def b 7 putX pop a == b ==
% expect: (1,2,3)
% expect: (1,2,3)
