% recursion that is not a tail call fills the execution stack; a tail call does not
/down { 1 add down 0 pop } bind def
{ 0 down } stopped = $error /errorname get =
/tail { dup 100000 lt { 1 add tail } if } bind def 0 tail =
% expect: true
% expect: execstackoverflow
% expect: 100000
