% a path works on any dictionary, e.g. one bound to a name
/config << /size << /x 10 /y 20 >> >> def config .size.x config .size.y mul =
% expect: 200
