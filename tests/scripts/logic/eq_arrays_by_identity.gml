% arrays and dictionaries are equal only when they are the same object
[1 2] [1 2] eq = [1 2] dup eq = 1 dict 1 dict eq = currentdict currentdict eq =
% expect: false
% expect: true
% expect: false
% expect: true
