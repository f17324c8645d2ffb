% mark pushes a mark object
mark dup type = ==
% expect: marktype
% expect: -mark-
