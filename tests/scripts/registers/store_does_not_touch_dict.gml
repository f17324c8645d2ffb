% registers are not dictionary entries
/x 100 def {usereg 1 !x :x x} exec = = currentdict /x get =
% expect: 100
% expect: 1
% expect: 100
