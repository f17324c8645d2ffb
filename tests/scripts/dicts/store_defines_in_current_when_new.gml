% store of a new name defines it in the current dictionary
5 dict dup begin /fresh 7 store end /fresh known = /fresh where =
% expect: true
% expect: false
