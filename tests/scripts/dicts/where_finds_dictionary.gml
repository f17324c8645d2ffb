% where returns the dictionary that defines a name, and true; or just false
/q 1 def /q where = userdict eq = /add where pop systemdict eq = /nosuch where =
% expect: true
% expect: true
% expect: true
% expect: false
