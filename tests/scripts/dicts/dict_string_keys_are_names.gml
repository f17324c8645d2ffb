% a string key and a name key with the same text are the same key
<< "str" 1 >> /str get = << /str 2 >> "str" get = << /k 1 >> dup "k" 5 put /k get =
% expect: 1
% expect: 2
% expect: 5
