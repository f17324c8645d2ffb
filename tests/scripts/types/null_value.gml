% null pushes the null object; it prints as null with ==
null dup == type = null null eq = [null] ==
% expect: null
% expect: nulltype
% expect: true
% expect: [null]
