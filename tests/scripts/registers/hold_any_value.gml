% registers hold any value: strings, arrays, vectors, dictionaries
{usereg "s" !a [1 2] !b (1,2,3) !c << /k 9 >> !d :a == :b == :c == :d /k get =} exec
% expect: "s"
% expect: [1 2]
% expect: (1,2,3)
% expect: 9
