% currentdict is the top of the dictionary stack
currentdict userdict eq = 3 dict dup begin currentdict eq = end
% expect: true
% expect: true
