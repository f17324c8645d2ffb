% known looks only in the given dictionary
/k 1 def userdict /k known = 5 dict /k known = systemdict /add known = systemdict /k known =
% expect: true
% expect: false
% expect: true
% expect: false
