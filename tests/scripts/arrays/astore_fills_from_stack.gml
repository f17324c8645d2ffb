% astore fills the array from the stack, the deepest value first
1 2 3 3 array astore == "a" "b" [0 0] astore ==
% expect: [1 2 3]
% expect: ["a" "b"]
