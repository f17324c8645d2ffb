% cvs writes into the given string: the rest of it is kept, and the result shares its storage
/buf "........" def 42 buf cvs pop buf == 7 buf cvs 0 65 put buf ==
% expect: "42......"
% expect: "A2......"
