% booleans cannot be ordered; the operands stay
{true false gt} stopped = $error /errorname get = pstack
% expect: true
% expect: typecheck
% expect: false
% expect: true
