% dividing by zero is undefinedresult; the operands stay on the stack
{1 0 div} stopped = $error /errorname get = pstack
{1.5 0.0 div} stopped = $error /errorname get = count =
% expect: true
% expect: undefinedresult
% expect: 0
% expect: 1
% expect: true
% expect: undefinedresult
% expect: 4
