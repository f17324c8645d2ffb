% exec of an executable name looks it up and runs it
/sq {dup mul} def 5 /sq cvx exec = 1 2 /add cvx exec =
% expect: 25
% expect: 3
