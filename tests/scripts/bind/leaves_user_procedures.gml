% bind only replaces names of operators; user procedures stay names
/sq {dup mul} def /f {sq} bind def /sq {pop 0} def 3 f = /f load ==
% expect: 0
% expect: {sq}
