% stopped catches an error; $error /errorname names it
{1 "a" add} stopped pstack $error /errorname get ==
% expect: true
% expect: "a"
% expect: 1
% expect: /typecheck
