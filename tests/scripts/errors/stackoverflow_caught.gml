% a stack overflow can be caught; after clearing the full stack the script goes on
{ {1} loop } stopped pop clear $error /errorname get = "ok" =
% expect: stackoverflow
% expect: ok
