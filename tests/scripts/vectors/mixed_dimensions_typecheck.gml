% a 2D and a 3D vector do not combine; the operands stay
{(1,2) (1,2,3) add} stopped = $error /errorname get = pstack
% expect: true
% expect: typecheck
% expect: (1,2,3)
% expect: (1,2)
