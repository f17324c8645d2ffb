% a failing path leaves the dictionary on the stack
{<< /a 1 >> .zz} stopped = $error /errorname get = type =
% expect: true
% expect: undefined
% expect: dicttype
