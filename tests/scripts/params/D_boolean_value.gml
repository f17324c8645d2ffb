% true and false are booleans
% args: -D flag=true
/flag false default flag = flag type =
% expect: true
% expect: booleantype
