% put into systemdict is refused too, and the operands stay
{systemdict /x 1 put} stopped = $error /errorname get = count =
% expect: true
% expect: invalidaccess
% expect: 3
